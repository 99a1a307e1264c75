# Installation and the Debian package (issue 8): `cmake --install` lays out a desktop
# program under the prefix, `cmake --build BUILD --target package` makes
# BUILD/cranelab_<version>_<arch>.deb. See docs/install.md.
#
#   bin/cranelab, bin/cranelab-emulator
#   libexec/cranelab/cranelab-gui           (the window; `cranelab gui` executes it)
#   libexec/cranelab/cranelab-report        (`cranelab report` executes it)
#   libexec/cranelab/cranelab-export        (`cranelab export` executes it)
#   share/cranelab/{params,gains,...}/...   (resources/ but its icons)
#   share/applications/io.github.cranelab.CraneLab.desktop
#   share/metainfo/io.github.cranelab.CraneLab.metainfo.xml
#   share/icons/hicolor/{scalable,16x16,...,256x256}/apps/cranelab.{svg,png}
#   share/man/man1/cranelab.1.gz, cranelab-emulator.1.gz (help2man on the --help texts)
#
# The build tree gets the same share/cranelab/ in ${CMAKE_BINARY_DIR}/share/cranelab, so
# build/app/cranelab finds its data as /usr/bin/cranelab does (app/config/resource_paths.h).
include(GNUInstallDirs)

set(CRANELAB_APP_ID io.github.cranelab.CraneLab)
set(CRANELAB_ICON_SIZES 16 32 48 64 128 256)
set(CRANELAB_ICON_SVG ${PROJECT_SOURCE_DIR}/resources/icons/cranelab.svg)
# Everything in resources/ but the icons is shipped data (params/, gains/, experiments/, ...).
# CONFIGURE_DEPENDS: a file or folder added there is picked up by the next build.
file(GLOB_RECURSE CRANELAB_DATA_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/resources
     ${PROJECT_SOURCE_DIR}/resources/*)
list(FILTER CRANELAB_DATA_FILES EXCLUDE REGEX "^icons/|(^|/)\\.|~$")  # no icons, hidden, backups

# --- the build tree's share/cranelab: one copy command per file, redone when it changes ------
set(data_outputs)
foreach(rel IN LISTS CRANELAB_DATA_FILES)
  set(out ${CMAKE_BINARY_DIR}/share/cranelab/${rel})
  add_custom_command(OUTPUT ${out}
                     COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/resources/${rel} ${out}
                     DEPENDS ${PROJECT_SOURCE_DIR}/resources/${rel}
                     COMMENT "Copying resources/${rel} to share/cranelab" VERBATIM)
  list(APPEND data_outputs ${out})
endforeach()
add_custom_target(cranelab_shipped_data ALL DEPENDS ${data_outputs})
add_dependencies(cranelab cranelab_shipped_data)

# --- icons: PNG sizes rendered from the SVG -------------------------------------------------
find_program(CRANELAB_RSVG_CONVERT rsvg-convert)
if(NOT CRANELAB_RSVG_CONVERT)
  message(FATAL_ERROR "packaging: rsvg-convert not found; it renders the icon's PNG sizes "
                      "(Debian package librsvg2-bin, installed by ./setup.sh)")
endif()
set(icon_outputs)
foreach(size IN LISTS CRANELAB_ICON_SIZES)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/cranelab.png)
  add_custom_command(OUTPUT ${out}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
                     COMMAND ${CRANELAB_RSVG_CONVERT} --width ${size} --height ${size}
                             --output ${out} ${CRANELAB_ICON_SVG}
                     DEPENDS ${CRANELAB_ICON_SVG}
                     COMMENT "Rendering icon ${size}x${size}" VERBATIM)
  list(APPEND icon_outputs ${out})
endforeach()

# --- man page: help2man on `cranelab --help`, with each command's --help as a section ----
find_program(CRANELAB_HELP2MAN help2man)
find_program(CRANELAB_GZIP gzip)
if(NOT CRANELAB_HELP2MAN OR NOT CRANELAB_GZIP)
  message(FATAL_ERROR "packaging: help2man and gzip are needed for the man page "
                      "(Debian packages help2man and gzip, installed by ./setup.sh)")
endif()
set(man_pages)
# cranelab_man_page(TARGET SUMMARY VERSION [SUBCOMMAND...]): VERSION "" = ask `TARGET --version`.
function(cranelab_man_page target summary version)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${target}.1)
  string(JOIN "," subcommands ${ARGN})  # ',' not ';': one argument on the command line
  add_custom_command(OUTPUT ${page} ${page}.gz
                     COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}>
                             -DHELP2MAN=${CRANELAB_HELP2MAN} -DGZIP=${CRANELAB_GZIP}
                             -DNAME=${summary} -DVERSION_STRING=${version}
                             -DINCLUDE_IN=${CMAKE_CURRENT_SOURCE_DIR}/${target}.h2m
                             -DSUBCOMMANDS=${subcommands} -DOUT=${page}
                             -P ${CMAKE_CURRENT_SOURCE_DIR}/make_manpage.cmake
                     DEPENDS ${target} ${CMAKE_CURRENT_SOURCE_DIR}/make_manpage.cmake
                             ${CMAKE_CURRENT_SOURCE_DIR}/${target}.h2m
                     COMMENT "Generating the man page ${target}.1 with help2man" VERBATIM)
  set(man_pages ${man_pages} ${page}.gz PARENT_SCOPE)
endfunction()
cranelab_man_page(cranelab "operator and lab program for a laboratory tower crane" ""
                  gui simulate run params compare export report)
# cranelab-emulator has no --version.
cranelab_man_page(cranelab-emulator "the crane's side of the CraneLab serial protocol on a pty"
                  ${PROJECT_VERSION})
add_custom_target(cranelab_packaging_files ALL DEPENDS ${icon_outputs} ${man_pages})

# --- install rules ------------------------------------------------------------------------
install(TARGETS cranelab cranelab-emulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The operator window, executed by `cranelab gui` (app/gui/gui_launcher.h), not a command.
install(TARGETS cranelab-gui RUNTIME DESTINATION ${CRANELAB_GUI_LIBEXEC_DIR})
# `cranelab report`'s program (app/cli/helper_program.h), found where cranelab-gui is.
install(TARGETS cranelab-report cranelab-export RUNTIME DESTINATION ${CRANELAB_GUI_LIBEXEC_DIR})
foreach(rel IN LISTS CRANELAB_DATA_FILES)
  get_filename_component(subdir ${rel} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/${rel}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cranelab/${subdir})
endforeach()
install(FILES ${CRANELAB_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CRANELAB_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${CRANELAB_ICON_SVG}
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size IN LISTS CRANELAB_ICON_SIZES)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/cranelab.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# --- CPack: the Debian package -------------------------------------------------------------
set(CRANELAB_DEB_MAINTAINER "CraneLab maintainers <maintainers@cranelab.invalid>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME cranelab)
set(CPACK_PACKAGE_VENDOR "CraneLab")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "operator and lab program for a laboratory tower crane")
set(CPACK_PACKAGE_DESCRIPTION
    "CraneLab runs robust controllers on an INTECO laboratory tower crane or on its\n"
    "built-in simulator: conventional sliding mode control (SMC) and integral sliding\n"
    "mode control (ISMC) on a 4-DOF nonlinear model with friction. It has an operator\n"
    "GUI (3D view, live plots, live gains, emergency stop), a 1 kHz real-time loop on\n"
    "the simulator or a serial port, headless simulations to CSV and JSON, and\n"
    "cranelab-emulator, the crane's side of the serial protocol on a pseudo-terminal.")
string(JOIN "" CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_PACKAGE_CONTACT "${CRANELAB_DEB_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # cranelab_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CRANELAB_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends computed from the binaries' shared libraries (dpkg-shlibdeps, package dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The GUI draws through OpenGL: recommend Mesa's drivers (software rendering included).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR})
include(CPack)
