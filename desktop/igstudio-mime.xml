<?xml version="1.0" encoding="UTF-8"?>
<!-- The PLY polygon file format, which shared-mime-info does not know yet. -->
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
</mime-info>
