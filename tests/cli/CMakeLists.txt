# End-to-end checks of the installed package and the CLI.
add_test(NAME package.install_and_build_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package.install_and_build_consumer PROPERTIES LABELS slow TIMEOUT 1200 COST 50)

# auvplan_cli_test(NAME SCRIPT FOLDER TIMEOUT): a CMake script run against the CLI in its
# own work folder (ctest -j must not let two tests share one), label unit.
function(auvplan_cli_test name script folder timeout)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:auvplan_cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${folder} -P ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  # Each takes seconds to a minute, far above a unit test: started first, they overlap the
  # rest instead of running alone at the end (ctest -j orders by COST).
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT ${timeout} COST 20)
endfunction()

auvplan_cli_test(cli.bad_input bad_input_test.cmake bad_input 300)
auvplan_cli_test(cli.check_config check_config_test.cmake check_config 300)
auvplan_cli_test(cli.simulate_paper_demo simulate_test.cmake simulate 300)
auvplan_cli_test(cli.replay replay_test.cmake replay 300)
auvplan_cli_test(cli.train_evaluate train_evaluate_test.cmake train_evaluate 600)
auvplan_cli_test(cli.experiment experiment_test.cmake experiment 600)
auvplan_cli_test(cli.docs docs_test.cmake docs 300)
auvplan_cli_test(cli.perception perception_test.cmake perception 300)
auvplan_cli_test(cli.faults faults_test.cmake faults 900)
set_tests_properties(cli.faults PROPERTIES LABELS slow COST 100)
set_tests_properties(cli.experiment PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED-MPI")
