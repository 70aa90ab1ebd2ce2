# End-to-end checks of the installed package and the CLI.
add_test(NAME package.install_and_build_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package.install_and_build_consumer PROPERTIES LABELS slow TIMEOUT 1200)

add_test(NAME cli.bad_input
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:auvplan_cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad_input -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.cmake)
set_tests_properties(cli.bad_input PROPERTIES LABELS unit TIMEOUT 300)

add_test(NAME cli.simulate_paper_demo
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:auvplan_cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/simulate -P ${CMAKE_CURRENT_SOURCE_DIR}/simulate_test.cmake)
set_tests_properties(cli.simulate_paper_demo PROPERTIES LABELS unit TIMEOUT 300)

add_test(NAME cli.replay
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:auvplan_cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/replay -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.cmake)
set_tests_properties(cli.replay PROPERTIES LABELS unit TIMEOUT 300)

add_test(NAME cli.train_evaluate
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:auvplan_cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/train_evaluate -P ${CMAKE_CURRENT_SOURCE_DIR}/train_evaluate_test.cmake)
set_tests_properties(cli.train_evaluate PROPERTIES LABELS unit TIMEOUT 600)
