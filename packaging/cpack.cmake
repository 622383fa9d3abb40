# Install rules and the Debian package of Genu (CPack DEB): `make package`, or `cpack` in a build
# tree. Included at the end of the top-level CMakeLists.txt, so every target is known here. The GUI
# (target genu) and its desktop files are packaged when the tree has it.
include(GNUInstallDirs)

set(GENU_PACKAGE_MAINTAINER "Genu maintainers <genu@upv.es>" CACHE STRING
    "The Maintainer field of the .deb and of its changelog (Name <address>)")
set(GENU_DEBIAN_REVISION 1 CACHE STRING "The Debian revision of the package (version ${PROJECT_VERSION}-REVISION)")

set(genu_packaging_dir "${PROJECT_SOURCE_DIR}/packaging")
set(genu_packaging_build_dir "${PROJECT_BINARY_DIR}/packaging")
set(genu_data_dir "${CMAKE_INSTALL_DATADIR}/genu")
set(genu_doc_dir "${CMAKE_INSTALL_DATADIR}/doc/genu")
set(genu_app_id es.upv.Genu)

# The changelog names the version the package has; a mismatch would mislead anyone upgrading.
file(STRINGS "${genu_packaging_dir}/changelog" genu_changelog_head LIMIT_COUNT 1)
set(genu_deb_version "${PROJECT_VERSION}-${GENU_DEBIAN_REVISION}")
string(FIND "${genu_changelog_head}" "genu (${genu_deb_version}) " genu_changelog_match)
if(NOT genu_changelog_match EQUAL 0)
  message(FATAL_ERROR "packaging/changelog: the first entry must be 'genu (${genu_deb_version}) ...', "
                      "the version of the package; it is '${genu_changelog_head}'")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${genu_packaging_dir}/changelog")

# --- programs -----------------------------------------------------------------------------------
install(TARGETS genu-cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if(TARGET genu)
  install(TARGETS genu RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# --- resources: /usr/share/genu/{robots,protocols,hardware} -------------------------------------
# The migrations, protocol templates, the built-in robot and the GUI's translations and icons are
# compiled into the programs; the JSON files here are what a researcher copies and edits
# (--robot FILE, hw check --config FILE) and what hw check finds by default.
foreach(kind robots protocols hardware)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/resources/${kind}" DESTINATION "${genu_data_dir}"
          FILES_MATCHING PATTERN "*.json")
endforeach()

# --- documentation: compressed with gzip -9n (no name, no time stamp: the same bytes every build) --
set(genu_package_outputs "")
# Ninja makes an output's folder itself, make does not.
file(MAKE_DIRECTORY "${genu_packaging_build_dir}")
function(genu_gzip source output)
  add_custom_command(OUTPUT "${output}"
                     COMMAND sh -c "gzip -9n -c \"$1\" > \"$2\"" sh "${source}" "${output}"
                     DEPENDS "${source}" VERBATIM)
  set(genu_package_outputs ${genu_package_outputs} "${output}" PARENT_SCOPE)
endfunction()

genu_gzip("${genu_packaging_dir}/changelog" "${genu_packaging_build_dir}/changelog.Debian.gz")
genu_gzip("${genu_packaging_dir}/genu-cli.1" "${genu_packaging_build_dir}/genu-cli.1.gz")
install(FILES "${genu_packaging_dir}/copyright" "${genu_packaging_build_dir}/changelog.Debian.gz"
        DESTINATION "${genu_doc_dir}")
install(FILES "${genu_packaging_build_dir}/genu-cli.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
install(FILES "${genu_packaging_dir}/lintian-overrides" DESTINATION "${CMAKE_INSTALL_DATADIR}/lintian/overrides"
        RENAME genu)

# --- the GUI's desktop entry, AppStream metadata, icons and man page -----------------------------
set(GENU_ICON_SIZES 16 22 24 32 48 64 128 256 512)
if(TARGET genu)
  genu_gzip("${genu_packaging_dir}/genu.1" "${genu_packaging_build_dir}/genu.1.gz")
  install(FILES "${genu_packaging_build_dir}/genu.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
  install(FILES "${genu_packaging_dir}/genu.desktop" DESTINATION "${CMAKE_INSTALL_DATADIR}/applications"
          RENAME "${genu_app_id}.desktop")
  install(FILES "${genu_packaging_dir}/${genu_app_id}.metainfo.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
  install(FILES "${genu_packaging_dir}/icons/genu.svg" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps"
          RENAME "${genu_app_id}.svg")
  # The PNG sizes are rendered from the one SVG at build time (packaging/install-deps.sh installs
  # rsvg-convert), so that the drawing has a single source.
  find_program(GENU_RSVG_CONVERT rsvg-convert REQUIRED)
  foreach(size IN LISTS GENU_ICON_SIZES)
    set(png "${genu_packaging_build_dir}/icons/${size}x${size}/${genu_app_id}.png")
    add_custom_command(OUTPUT "${png}"
                       COMMAND "${CMAKE_COMMAND}" -E make_directory "${genu_packaging_build_dir}/icons/${size}x${size}"
                       COMMAND "${GENU_RSVG_CONVERT}" --width ${size} --height ${size} --format png
                               --output "${png}" "${genu_packaging_dir}/icons/genu.svg"
                       DEPENDS "${genu_packaging_dir}/icons/genu.svg" VERBATIM)
    list(APPEND genu_package_outputs "${png}")
    install(FILES "${png}" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
  endforeach()
endif()
add_custom_target(genu_package_files ALL DEPENDS ${genu_package_outputs})

# --- the .deb ------------------------------------------------------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME genu)
set(CPACK_PACKAGE_VENDOR "The Genu authors")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "knee-rehabilitation robot controller and clinician application")
# A bracket argument: the text has semicolons, which a quoted list would swallow.
set(CPACK_PACKAGE_DESCRIPTION [=[Genu drives the UPV 3UPS+RPU parallel robot for knee rehabilitation and
diagnosis. Therapists manage patients and exercise protocols and run therapy
sessions; a real-time controller with gravity compensation estimates the
patient's leg mass online, without a force sensor. Without the robot every
exercise runs on a digital twin.

The clinic data is kept in a SQLite file per user or on a clinic's PostgreSQL
server, with user accounts and an audit trail. genu-cli gives scripts the same
functions.]=])
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE "${GENU_DEBIAN_REVISION}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${GENU_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Libraries the programs link come from dpkg-shlibdeps; Qt's plugins are loaded at run time, which no
# linker records: the SQL drivers (SQLite the default database, PostgreSQL a clinic's server), SVG.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6sql6-psql, sqlite3")
if(TARGET genu)
  # The GUI's SVG icons need Qt's SVG image and icon-engine plugins; Wayland sessions its plugin.
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libqt6svg6")
  string(APPEND CPACK_DEBIAN_PACKAGE_RECOMMENDS ", qt6-wayland")
endif()
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "postgresql-client")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_SOURCE_GENERATOR "")
# cpack installs what is built and does not build everything first (`make package` builds first): the
# package test runs cpack in a built tree while other tests run, and must not start a build there.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
include(CPack)
