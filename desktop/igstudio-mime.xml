<?xml version="1.0" encoding="UTF-8"?>
<!-- The PLY and OFF polygon file formats, which shared-mime-info does not know yet (it knows
     OBJ, STL and glTF: model/obj, model/stl, model/gltf+json, model/gltf-binary). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="model/x-ply">
    <comment>PLY 3D model</comment>
    <alias type="application/x-ply"/>
    <glob pattern="*.ply"/>
    <magic priority="50">
      <match type="string" offset="0" value="ply\n"/>
      <match type="string" offset="0" value="ply\r\n"/>
    </magic>
  </mime-type>
  <mime-type type="model/x-off">
    <comment>OFF 3D model (Object File Format)</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.off"/>
    <magic priority="50">
      <match type="string" offset="0" value="OFF"/>
      <match type="string" offset="0" value="COFF"/>
      <match type="string" offset="0" value="NOFF"/>
      <match type="string" offset="0" value="CNOFF"/>
    </magic>
  </mime-type>
</mime-info>
