add_executable(cli_tests config_test.cpp recorder_test.cpp number_text_test.cpp
                         recording_file_test.cpp replay_loader_test.cpp)
target_link_libraries(cli_tests PRIVATE cranelab_app cranelab_export GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE CRANELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

add_test(NAME cli.bad_input_and_exit_codes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:cranelab>)
set_tests_properties(cli.bad_input_and_exit_codes PROPERTIES LABELS cli)

# docs/comparison.md's tables are what `cranelab compare` computes today (a document is a
# claim: a changed controller or plant that changes a figure fails here until regenerated).
add_test(NAME cli.comparison_doc_is_current
         COMMAND $<TARGET_FILE:cranelab> compare --check ${PROJECT_SOURCE_DIR}/docs/comparison.md)
set_tests_properties(cli.comparison_doc_is_current PROPERTIES LABELS cli)
# docs/reproduction.md's tables are what `cranelab report` computes today, likewise.
add_test(NAME cli.reproduction_doc_is_current
         COMMAND $<TARGET_FILE:cranelab> report --check ${PROJECT_SOURCE_DIR}/docs/reproduction.md)
set_tests_properties(cli.reproduction_doc_is_current PROPERTIES LABELS cli)

# Experiment files end to end (docs/experiments.md): the runners agree event for event, the
# shipped examples run, and bad files, simulator-only steps on a serial crane and crane
# options with --experiment are refused.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(case runners examples refusals)
  add_test(NAME cli.experiment_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/experiment_test.py ${case}
                   --cranelab $<TARGET_FILE:cranelab> --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.experiment_${case} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
# The real-time run's timing is what it compares: not beside other tests.
set_tests_properties(cli.experiment_runners PROPERTIES RUN_SERIAL TRUE)

# `cranelab report` with no display: its figures, report.html, its values against `cranelab
# simulate --metrics`, its refusals and failed writes (docs/reproduction.md, "The report").
add_test(NAME cli.report
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py
                 --cranelab $<TARGET_FILE:cranelab> --source ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.report PROPERTIES LABELS cli TIMEOUT 300)

# `cranelab export --to mat` read back with SciPy. Debian's own python3 (/usr/bin), where
# python3-scipy is installed, not one an environment (pyenv, a venv) puts first in PATH.
find_program(CRANELAB_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CRANELAB_DEBIAN_PYTHON3)
  find_program(CRANELAB_DEBIAN_PYTHON3 python3 REQUIRED)
endif()
add_test(NAME cli.export_mat_round_trip
         COMMAND ${CRANELAB_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/export_mat_test.py
                 $<TARGET_FILE:cranelab>)
set_tests_properties(cli.export_mat_round_trip PROPERTIES LABELS cli TIMEOUT 300)
