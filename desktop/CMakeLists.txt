# Desktop integration: a menu entry that opens .ply files, the PLY file type, and the icon,
# installed where freedesktop.org desktops look for them.
include(GNUInstallDirs)
install(FILES igstudio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES igstudio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME igstudio.xml)
install(FILES igstudio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
