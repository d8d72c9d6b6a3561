# `cmake --install` and the Debian package (cpack -G DEB).
# Layout under the prefix: bin/replay, bin/kicklab, lib/kicklab/kicklab-media.so (found relative to
# the executables, media.h), share/kicklab/ (the data folder, which the
# executables find relative to themselves, see config/include/kicklab/config/data_dir.h),
# share/doc/kicklab/.
set(CMAKE_INSTALL_DOCDIR share/doc/kicklab)
include(GNUInstallDirs)

install(TARGETS replay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The video and chart module, where the executables look for it (media/include/kicklab/media/media.h).
install(TARGETS kicklab_media_module LIBRARY DESTINATION lib/kicklab)
if(KICKLAB_BUILD_APP)
  install(TARGETS kicklab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kicklab)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME kicklab)
set(CPACK_PACKAGE_VENDOR KickLab)
set(CPACK_PACKAGE_CONTACT "KickLab developers <kicklab@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Kick-decision analysis for RoboCup SPL: behavior logs, video sync, replay, labels, reports")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The runtime libraries (FFmpeg, Qt, SQLite, yaml-cpp, protobuf, ...) come from dpkg-shlibdeps,
# so `apt install ./kicklab_*.deb` pulls them in.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
