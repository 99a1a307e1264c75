add_test(NAME e2e.serial_run_against_emulator
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/serial_e2e_test.sh $<TARGET_FILE:cranelab>
                 $<TARGET_FILE:cranelab-emulator>)
set_tests_properties(e2e.serial_run_against_emulator PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL TRUE)
