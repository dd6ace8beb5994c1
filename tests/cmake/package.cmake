# Installing: the .deb (cpack) unpacked and run from / with no source tree (Release build only:
# the sanitizer build's binary is not one to ship).
if(GW_SANITIZE)
  return()
endif()
add_test(NAME package_deb_runs_unpacked_from_root
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/check_deb.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/package)
