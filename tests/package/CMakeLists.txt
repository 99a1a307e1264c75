# Tests of the installation and the Debian package (issue 8, docs/install.md), label "package".
add_executable(resource_paths_test resource_paths_test.cpp)
target_link_libraries(resource_paths_test PRIVATE cranelab_app GTest::gtest_main)
target_compile_definitions(resource_paths_test PRIVATE
  CRANELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CRANELAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CRANELAB_TEST_EXE_DIR="$<TARGET_FILE_DIR:resource_paths_test>")
add_dependencies(resource_paths_test cranelab_shipped_data)

# InstalledTree.* runs only from an installed tree (package.install_tree).
add_test(NAME package.resource_paths
         COMMAND resource_paths_test --gtest_filter=-InstalledTree.*)
add_test(NAME package.desktop_file_validates
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_metadata_test.sh desktop
                 ${PROJECT_SOURCE_DIR}/packaging/io.github.cranelab.CraneLab.desktop)
add_test(NAME package.metainfo_validates
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_metadata_test.sh metainfo
                 ${PROJECT_SOURCE_DIR}/packaging/io.github.cranelab.CraneLab.metainfo.xml)
add_test(NAME package.install_tree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_tree_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_VERSION} $<TARGET_FILE:resource_paths_test>)
add_test(NAME package.deb_installs_in_clean_root
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_chroot_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_VERSION})
set_tests_properties(package.resource_paths package.desktop_file_validates
                     package.metainfo_validates PROPERTIES LABELS package TIMEOUT 60)
set_tests_properties(package.install_tree PROPERTIES LABELS package TIMEOUT 300)
# Builds the package, bootstraps a Debian root on a first run (cached afterwards in
# /var/cache/cranelab-test), installs the package there. Needs root; skipped (77) otherwise.
set_tests_properties(package.deb_installs_in_clean_root PROPERTIES
                     LABELS package TIMEOUT 1200 SKIP_RETURN_CODE 77 RUN_SERIAL ON)
