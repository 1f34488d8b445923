# What `cmake --install` puts beside the programs (the programs and their manual pages are
# app/CMakeLists.txt's): the desktop entry, the AppStream metainfo, the icon in the hicolor sizes,
# the protocols and norms as files a clinic can read, the documentation, the licence and the Debian
# changelog. The package (CPack, top-level CMakeLists.txt) is made of the same install rules.
include(GNUInstallDirs)

# The version is the project's: the metainfo and the changelog must have an entry for it.
foreach(f io.github.swaylab.SwayLab.metainfo.xml debian/changelog)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${f} text)
  if(NOT text MATCHES "release version=\"${PROJECT_VERSION}\"" AND NOT text MATCHES "^swaylab \\(${PROJECT_VERSION}\\)")
    message(FATAL_ERROR "resources/${f} has no entry for version ${PROJECT_VERSION}: add one")
  endif()
endforeach()

set(doc ${CMAKE_INSTALL_DATADIR}/doc/swaylab)  # not DOCDIR: that is share/doc/SwayLab
if(SWAYLAB_BUILD_GUI)
  install(FILES swaylab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES io.github.swaylab.SwayLab.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES icons/swaylab.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  # The bitmaps, rendered from the SVG with librsvg's rsvg-convert.
  find_program(RSVG_CONVERT rsvg-convert REQUIRED)
  set(pngs)
  foreach(size 16 22 24 32 48 64 128 256)
    set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/swaylab.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
      COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} -o ${png} ${CMAKE_CURRENT_SOURCE_DIR}/icons/swaylab.svg
      DEPENDS icons/swaylab.svg VERBATIM)
    list(APPEND pngs ${png})
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
  add_custom_target(swaylab_icons ALL DEPENDS ${pngs})
endif()

# Protocols and norms, as the programs have them compiled in, with the document that explains them.
install(FILES protocols/protocols.json DESTINATION ${CMAKE_INSTALL_DATADIR}/swaylab/protocols)
install(FILES norms/bds2016.json norms/pds2017.json DESTINATION ${CMAKE_INSTALL_DATADIR}/swaylab/norms)
install(FILES ${CMAKE_SOURCE_DIR}/docs/protocols-and-norms.md DESTINATION ${CMAKE_INSTALL_DATADIR}/swaylab)

# Documentation, licence (the Debian copyright file and the GPL's text), changelog.
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/docs/user-guide.md ${CMAKE_SOURCE_DIR}/docs/cli.md
              ${CMAKE_SOURCE_DIR}/docs/serial-protocol.md ${CMAKE_SOURCE_DIR}/docs/firmware.md
              ${CMAKE_SOURCE_DIR}/docs/trial-file.md ${CMAKE_SOURCE_DIR}/docs/phone-placement.md
              ${CMAKE_SOURCE_DIR}/docs/protocols-and-norms.md
        DESTINATION ${doc})
install(FILES debian/copyright ${CMAKE_SOURCE_DIR}/LICENSE DESTINATION ${doc})
set(changelog ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz)
add_custom_command(OUTPUT ${changelog}
  COMMAND gzip -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${changelog}
  DEPENDS debian/changelog VERBATIM)
add_custom_target(swaylab_changelog ALL DEPENDS ${changelog})
install(FILES ${changelog} DESTINATION ${doc})
