# docs/EXPERIMENTS.md and every committed summary.md are what `auvplan docs` generates
# from the committed results; a changed note or summary is found, and regenerating
# restores it byte for byte.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(EXPS ${SOURCE_DIR}/configs/experiments)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

expect(committed CODE 0 STREAM o EXPECT "generated files are up to date"
  COMMAND docs --results ${SOURCE_DIR}/docs/results --experiments ${EXPS}
    --out ${SOURCE_DIR}/docs/EXPERIMENTS.md --check)

# A copy, then one hand edit in each kind of generated input or output.
file(COPY ${SOURCE_DIR}/docs/results DESTINATION ${WORK_DIR})
file(COPY ${SOURCE_DIR}/docs/EXPERIMENTS.md DESTINATION ${WORK_DIR})
set(R ${WORK_DIR}/results)
set(ARGS --results ${R} --experiments ${EXPS} --out ${WORK_DIR}/EXPERIMENTS.md)
file(APPEND ${R}/fig09_main/summary.md "A number typed in by hand.\n")
file(APPEND ${R}/fig09_main/README.md "A new sentence of the notes.\n")
expect(stale CODE 1 STREAM e EXPECT "differs" "fig09_main/summary.md" "EXPERIMENTS.md"
  COMMAND docs ${ARGS} --check)

expect(regenerate CODE 0 STREAM o EXPECT "docs: wrote" COMMAND docs ${ARGS})
expect(fresh CODE 0 STREAM o EXPECT "up to date" COMMAND docs ${ARGS} --check)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${SOURCE_DIR}/docs/results/fig09_main/summary.md
  ${R}/fig09_main/summary.md RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "regenerating did not restore fig09_main/summary.md")
endif()
file(READ ${WORK_DIR}/EXPERIMENTS.md md)
string(FIND "${md}" "A new sentence of the notes." at)
if(at EQUAL -1)
  message(FATAL_ERROR "EXPERIMENTS.md does not carry the experiment's notes")
endif()

# A results folder must say how its numbers were made.
file(REMOVE ${R}/fig09_main/README.md)
expect(no_notes CODE 2 STREAM e EXPECT "fig09_main/README.md" COMMAND docs ${ARGS} --check)
