# Desktop integration: a menu entry that opens model files (PLY, OBJ, STL, OFF, glTF), the PLY
# and OFF file types (shared-mime-info has the others), and the icon,
# installed where freedesktop.org desktops look for them.
include(GNUInstallDirs)
install(FILES igstudio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES igstudio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME igstudio.xml)
install(FILES igstudio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
