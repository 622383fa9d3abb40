# The distribution's hardening flags, as a Debian package build gets them from dpkg-buildflags
# (hardening=+all): fortify, stack protector, stack-clash and CET protection, format checks,
# relro and now; PIE through CMake. Only the hardening flags are taken: -O and -g stay the build
# type's, so RelWithDebInfo, Release and the presets keep their optimisation.
# Not with sanitizers (they bring their own runtime) nor without optimisation (fortify needs it).
include(CheckPIESupported)
check_pie_supported(LANGUAGES CXX)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(GENU_DPKG_BUILDFLAGS dpkg-buildflags)
if(NOT GENU_DPKG_BUILDFLAGS)
  message(STATUS "Genu: no dpkg-buildflags: built without the distribution's hardening flags")
  return()
endif()

set(genu_hardening_compile "")
set(genu_hardening_link "")
foreach(kind CPPFLAGS CXXFLAGS LDFLAGS)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env DEB_BUILD_MAINT_OPTIONS=hardening=+all
                          "${GENU_DPKG_BUILDFLAGS}" --get ${kind}
                  OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  foreach(flag IN LISTS flags)
    if(flag MATCHES "^-D_FORTIFY_SOURCE|^-fstack-protector|^-fstack-clash-protection|^-fcf-protection|^-Wformat|^-Werror=format-security")
      list(APPEND genu_hardening_compile "${flag}")
    elseif(flag MATCHES "^-Wl,-z,")
      list(APPEND genu_hardening_link "${flag}")
    endif()
  endforeach()
endforeach()
message(STATUS "Genu: hardening flags from dpkg-buildflags: ${genu_hardening_compile} ${genu_hardening_link}")

set(genu_optimised "$<NOT:$<CONFIG:Debug>>")
foreach(flag IN LISTS genu_hardening_compile)
  if(flag MATCHES "^-D_FORTIFY_SOURCE")
    target_compile_options(genu_warnings INTERFACE "$<${genu_optimised}:${flag}>")
  else()
    target_compile_options(genu_warnings INTERFACE "${flag}")
  endif()
endforeach()
target_link_options(genu_warnings INTERFACE ${genu_hardening_link})
