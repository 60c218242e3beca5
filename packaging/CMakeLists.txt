# SPDX-License-Identifier: GPL-3.0-or-later
# What the Debian packages carry besides the programs and the model (components: see
# cmake/NeurohandPackaging.cmake): desktop entry, udev rules, man pages, kiosk session,
# translations, documentation, copyright and changelog.
set(NEUROHAND_PACKAGE_MAINTAINER "NeuroHand maintainers <maintainers@neurohand.invalid>"
    CACHE STRING "Maintainer field of the Debian packages")
set(NEUROHAND_PACKAGE_RELEASE "1" CACHE STRING "Debian revision of the packages")

install(FILES neurohand.desktop DESTINATION share/applications COMPONENT gui)
install(FILES udev/60-neurohand-epoc.rules udev/60-neurohand-exo.rules
        DESTINATION lib/udev/rules.d COMPONENT udev)

# Man pages: the version substituted, then `gzip -9n` (reproducible: no name, no time stamp).
find_program(NEUROHAND_GZIP gzip REQUIRED)
function(_neurohand_gzip input output)
    execute_process(COMMAND "${NEUROHAND_GZIP}" -9nc INPUT_FILE "${input}" OUTPUT_FILE "${output}"
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "gzip ${input} failed: ${rc}")
    endif()
endfunction()

set(_nh_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(_nh_man_pages neurohand-cli)
if(NEUROHAND_BUILD_GUI)
    list(APPEND _nh_man_pages neurohand)
endif()
if(NEUROHAND_TRAINER_ENABLED)
    list(APPEND _nh_man_pages neurohand-train)
endif()
foreach(page IN LISTS _nh_man_pages)
    configure_file(man/${page}.1 "${_nh_generated}/man/${page}.1" @ONLY)
    _neurohand_gzip("${_nh_generated}/man/${page}.1" "${_nh_generated}/man/${page}.1.gz")
endforeach()
install(FILES "${_nh_generated}/man/neurohand-cli.1.gz" DESTINATION share/man/man1 COMPONENT cli)
if(NEUROHAND_BUILD_GUI)
    install(FILES "${_nh_generated}/man/neurohand.1.gz" DESTINATION share/man/man1 COMPONENT gui)
endif()

# Kiosk session: the user unit is installed but not enabled (`systemctl --user enable
# neurohand-kiosk.service` by the station's account); the autostart entry is only a file to copy
# into ~/.config/autostart, never /etc/xdg/autostart (that would start it for every desktop user).
if(NEUROHAND_BUILD_GUI)
    install(FILES kiosk/neurohand-kiosk.service DESTINATION lib/systemd/user COMPONENT gui)
    install(FILES kiosk/neurohand-kiosk.service kiosk/neurohand-kiosk.desktop
            DESTINATION share/neurohand/kiosk COMPONENT gui)
    # Translations: every .qm the build generates (also compiled into the GUI's resources).
    install(CODE "file(GLOB _nh_qm \"${PROJECT_BINARY_DIR}/translations/*.qm\")
if(_nh_qm)
    file(INSTALL \${_nh_qm} DESTINATION \"\${CMAKE_INSTALL_PREFIX}/share/neurohand/translations\")
endif()" COMPONENT gui)
endif()

# Documentation: the guides and their screenshots (whatever packaging/take-screenshots.sh made).
set(_nh_docs "${PROJECT_SOURCE_DIR}/docs")
install(FILES "${_nh_docs}/user-guide.md" "${_nh_docs}/user-guide.de.md"
              "${_nh_docs}/user-guide.ar.md" "${_nh_docs}/deployment.md"
        DESTINATION share/doc/neurohand COMPONENT docs OPTIONAL)
install(CODE "file(GLOB _nh_png \"${_nh_docs}/images/*.png\")
if(_nh_png)
    file(INSTALL \${_nh_png} DESTINATION \"\${CMAKE_INSTALL_PREFIX}/share/doc/neurohand/images\")
endif()" COMPONENT docs)

# copyright and changelog.Debian.gz of each package.
set(NEUROHAND_DEB_VERSION "${PROJECT_VERSION}-${NEUROHAND_PACKAGE_RELEASE}")
set(NEUROHAND_DEB_MAINTAINER "${NEUROHAND_PACKAGE_MAINTAINER}")
set(_nh_packages neurohand)
if(NEUROHAND_TRAINER_ENABLED)
    list(APPEND _nh_packages neurohand-trainer)
endif()
foreach(NEUROHAND_DEB_PACKAGE IN LISTS _nh_packages)
    set(dir "${_nh_generated}/doc/${NEUROHAND_DEB_PACKAGE}")
    configure_file(debian/changelog.in "${dir}/changelog.Debian" @ONLY)
    _neurohand_gzip("${dir}/changelog.Debian" "${dir}/changelog.Debian.gz")
    if(NEUROHAND_DEB_PACKAGE STREQUAL "neurohand")
        set(component docs)
    else()
        set(component trainer)
    endif()
    install(FILES debian/copyright "${dir}/changelog.Debian.gz"
            DESTINATION share/doc/${NEUROHAND_DEB_PACKAGE} COMPONENT ${component})
endforeach()
if(NEUROHAND_TRAINER_ENABLED)
    install(FILES "${_nh_generated}/man/neurohand-train.1.gz" DESTINATION share/man/man1
            COMPONENT trainer)
endif()
