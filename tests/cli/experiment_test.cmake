# auvplan experiment end to end on a reduced experiment (tests/cli/data/tiny_experiment.yaml:
# 2 methods x 1 scenario x 2 seeds, 5 tiny episodes each): single-process on two
# threads, then under `mpirun -n 2` into another folder. The two results.csv must be
# equal but for the wall-time columns; the report files exist and their numbers are
# in range; running again skips every finished run; bad input is one line, exit 2.
# Without mpirun the MPI half is skipped and the test says so (SKIPPED-MPI).
cmake_minimum_required(VERSION 3.20)  # IN_LIST
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(EXP ${SOURCE_DIR}/tests/cli/data/tiny_experiment.yaml)

# Columns of results.csv that depend on the machine's speed.
set(TIMING_COLUMNS train_wall_s compute_us_per_step)

# Reads results.csv into <out>_HEADER (a list) and <out>_ROWS (rows as ;-lists joined by |).
function(read_results file out)
  file(STRINGS ${file} lines)
  list(POP_FRONT lines header)
  string(REPLACE "," ";" header "${header}")
  set(${out}_HEADER "${header}" PARENT_SCOPE)
  set(${out}_LINES "${lines}" PARENT_SCOPE)
endfunction()

# The rows of results.csv without the timing columns, one string.
function(results_without_timing file out)
  read_results(${file} r)
  set(text "")
  foreach(line IN LISTS r_LINES)
    string(REPLACE "," ";" cells "${line}")
    set(i 0)
    foreach(name IN LISTS r_HEADER)
      list(GET cells ${i} v)
      if(NOT name IN_LIST TIMING_COLUMNS)
        string(APPEND text "${name}=${v} ")
      endif()
      math(EXPR i "${i} + 1")
    endforeach()
    string(APPEND text "\n")
  endforeach()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Every report file is there and the numbers of every row are in range.
function(check_report dir)
  foreach(f results.csv summary.md bars.png trajectories_paper.png learning_curves_paper.png episode_hv_paper.png
           episode_h_paper.png bars.svg trajectories_paper.svg learning_curves_paper.svg
           episode_hv_paper.svg episode_h_paper.svg)
    if(NOT EXISTS ${dir}/report/${f})
      message(FATAL_ERROR "experiment wrote no ${dir}/report/${f}")
    endif()
  endforeach()
  read_results(${dir}/report/results.csv r)
  list(LENGTH r_LINES n)
  if(NOT n EQUAL 4)
    message(FATAL_ERROR "results.csv has ${n} rows, expected 4 (2 methods x 2 seeds)")
  endif()
  foreach(line IN LISTS r_LINES)
    string(REPLACE "," ";" cells "${line}")
    set(i 0)
    foreach(name IN LISTS r_HEADER)
      list(GET cells ${i} v)
      math(EXPR i "${i} + 1")
      if(name MATCHES "rate$" AND (v LESS 0 OR v GREATER 1 OR v STREQUAL "nan"))
        message(FATAL_ERROR "results.csv: ${name} = ${v} is not a rate in [0, 1]:\n${line}")
      endif()
      if(name MATCHES "^(steps_mean|path_length_m_mean|energy_mean|train_wall_s|compute_us_per_step|env_steps)$"
         AND NOT v GREATER 0)
        message(FATAL_ERROR "results.csv: ${name} = ${v}, expected a positive number:\n${line}")
      endif()
      if(name STREQUAL "train_episodes" AND NOT v EQUAL 5)
        message(FATAL_ERROR "results.csv: train_episodes = ${v}, expected 5")
      endif()
    endforeach()
  endforeach()
  file(READ ${dir}/report/summary.md md)
  foreach(want "# Tiny experiment (CLI test)" "| parallax H+V (n=2) |" "| parallax H only (n=2) |" "the paper's 285"
          "Fig. 11(d): the paper finds" "## Notes")
    string(FIND "${md}" "${want}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "summary.md does not contain '${want}':\n${md}")
    endif()
  endforeach()
  if(md MATCHES "[ (]nan|[ (-]inf")
    message(FATAL_ERROR "summary.md prints a non-finite number:\n${md}")
  endif()
endfunction()

# Single process, two threads.
set(SINGLE ${WORK_DIR}/single)
string(TIMESTAMP t0 "%s")
expect(single CODE 0 STREAM o EXPECT "experiment tiny: 4 runs" "run hv / paper / seed 1: success" "wrote"
  COMMAND experiment ${EXP} --out ${SINGLE} --jobs 2)
string(TIMESTAMP t1 "%s")
math(EXPR single_s "${t1} - ${t0}")
message(STATUS "single process: ${single_s} s")
check_report(${SINGLE})
foreach(f result.json train_log.csv policy.auvpol eval/episode_000.csv eval/episode_000.meta.yaml)
  if(NOT EXISTS ${SINGLE}/runs/h/paper/seed_2/${f})
    message(FATAL_ERROR "experiment wrote no ${SINGLE}/runs/h/paper/seed_2/${f}")
  endif()
endforeach()

# The summary rebuilds from results.csv alone, byte for byte.
file(MAKE_DIRECTORY ${WORK_DIR}/rebuilt)
file(COPY ${SINGLE}/report/results.csv DESTINATION ${WORK_DIR}/rebuilt)
expect(report CODE 0 STREAM o EXPECT "report: wrote" COMMAND report ${WORK_DIR}/rebuilt --experiment ${EXP})
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${SINGLE}/report/summary.md
  ${WORK_DIR}/rebuilt/summary.md RESULT_VARIABLE same_summary)
if(NOT same_summary EQUAL 0)
  message(FATAL_ERROR "summary.md rebuilt from results.csv differs from the experiment's")
endif()
expect(report_missing CODE 2 STREAM e EXPECT "results.csv" COMMAND report ${WORK_DIR}/nothing --experiment ${EXP})
# A results.csv that does not fit the experiment file: one line, exit 2, no summary written.
file(READ ${SINGLE}/report/results.csv csv_text)
function(expect_unfit name text fragment)
  file(MAKE_DIRECTORY ${WORK_DIR}/${name})
  file(WRITE ${WORK_DIR}/${name}/results.csv "${text}")
  expect(${name} CODE 2 STREAM e EXPECT "${name}/results.csv" "${fragment}" COMMAND report
    ${WORK_DIR}/${name} --experiment ${EXP})
  if(EXISTS ${WORK_DIR}/${name}/summary.md)
    message(FATAL_ERROR "${name}: wrote a summary")
  endif()
endfunction()
string(REGEX REPLACE "\nh,paper,2," "\nzz,paper,2," unknown_method "${csv_text}")
expect_unfit(unfit_method "${unknown_method}" "method 'zz'")
string(REPLACE ",steps_mean," ",steps_meen," no_column "${csv_text}")
expect_unfit(unfit_column "${no_column}" "no column 'steps_mean'")
string(REGEX REPLACE "\nh,paper,2,[^\n]*" "" one_seed "${csv_text}")
expect_unfit(unfit_seeds "${one_seed}" "method 'h' has 1 seed(s)")

# Again: every run is finished, so all are skipped and the report is the same.
file(READ ${SINGLE}/report/results.csv before)
expect(again CODE 0 STREAM o EXPECT "finished before; skipped" "4 runs (4 finished before)"
  COMMAND experiment ${EXP} --out ${SINGLE})
file(READ ${SINGLE}/report/results.csv after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "re-running a finished experiment changed results.csv")
endif()

# An interrupted experiment resumes: delete one result (a run evaluated but not
# recorded) and one whole run; only those two are redone.
file(REMOVE ${SINGLE}/runs/hv/paper/seed_2/result.json)
file(REMOVE_RECURSE ${SINGLE}/runs/h/paper/seed_1)
expect(resume CODE 0 STREAM o EXPECT "4 runs (2 finished before)" COMMAND experiment ${EXP} --out ${SINGLE} --jobs 1)
results_without_timing(${SINGLE}/report/results.csv resumed)
file(WRITE ${WORK_DIR}/before.csv "${before}")
results_without_timing(${WORK_DIR}/before.csv first)
if(NOT first STREQUAL resumed)
  message(FATAL_ERROR "the resumed experiment differs from the first:\n${first}\n---\n${resumed}")
endif()

# Bad input: one line, exit 2, nothing run.
file(WRITE ${WORK_DIR}/bad.yaml "name: bad\nbase_config: ${SOURCE_DIR}/tests/cli/data/tiny_train.yaml\n"
  "scenarios: [{name: s, file: ${SOURCE_DIR}/configs/scenarios/paper_sim.yaml}]\n"
  "methods:\n  - name: a\n    overrides: {reward: {avoidanc: parallax_h}}\n")
expect(bad_override CODE 2 STREAM e EXPECT "bad.yaml:6:" "methods[0].overrides.reward.avoidanc: unknown key"
  COMMAND experiment ${WORK_DIR}/bad.yaml --out ${WORK_DIR}/bad)
expect(missing CODE 2 STREAM e EXPECT "missing.yaml" COMMAND experiment ${WORK_DIR}/missing.yaml)
expect(zero_jobs CODE 2 STREAM e EXPECT "--jobs" "not in range 1 to 1024" COMMAND experiment ${EXP} --jobs 0)
expect(many_jobs CODE 2 STREAM e EXPECT "--jobs" "not in range 1 to 1024" COMMAND experiment ${EXP} --jobs 1025)

# Two MPI ranks on this machine into another folder: the same results. CI's ThreadSanitizer
# stage runs the threaded half only (AUVPLAN_TEST_NO_MPI): OpenMPI's own threads are not ours.
if(DEFINED ENV{AUVPLAN_TEST_NO_MPI})
  message(STATUS "AUVPLAN_TEST_NO_MPI is set: the two-rank half of the test did not run")
  return()
endif()
find_program(MPIRUN NAMES mpirun mpiexec)
if(NOT MPIRUN)
  message(STATUS "SKIPPED-MPI: no mpirun on this machine; the two-rank half of the test did not run")
  return()
endif()
set(MPI_OUT ${WORK_DIR}/mpi)
string(TIMESTAMP t0 "%s")
# Root in CI containers, no shared-memory single-copy there, more ranks than cores allowed.
# Under the sanitizers (CI), Open MPI's own allocations at MPI_Init are reported as leaks
# at exit; ours are checked by every other run of this test.
execute_process(COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    "ASAN_OPTIONS=$ENV{ASAN_OPTIONS}:detect_leaks=0"
    OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1
    ${MPIRUN} -n 2 --bind-to none ${CLI} experiment ${EXP} --out ${MPI_OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
string(TIMESTAMP t1 "%s")
math(EXPR mpi_s "${t1} - ${t0}")
message(STATUS "mpirun -n 2: ${mpi_s} s (single process: ${single_s} s)\n${o}${e}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mpirun -n 2: exit code ${rc}\n${o}\n${e}")
endif()
foreach(want "on 2 process(es)" "[rank 0/2] run" "[rank 1/2] run" "wrote")
  string(FIND "${o}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "mpirun -n 2: the output does not mention '${want}':\n${o}\n${e}")
  endif()
endforeach()
check_report(${MPI_OUT})
results_without_timing(${MPI_OUT}/report/results.csv two_ranks)
if(NOT first STREQUAL two_ranks)
  message(FATAL_ERROR "two MPI ranks gave other results than one process:\n${first}\n---\n${two_ranks}")
endif()
