# check-config lists every problem of an invalid file, one line each, and exits 2;
# it also checks experiment files.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# expect_lines(name want_rc LINES substrings... [ALSO substrings...] COMMAND args...): the
# exit code; stderr has exactly one line per LINES substring, the i-th line containing
# the i-th; stdout and stderr together contain every ALSO substring.
function(expect_lines name want_rc)
  cmake_parse_arguments(PARSE_ARGV 2 A "" "" "LINES;ALSO;COMMAND")
  execute_process(COMMAND ${CLI} ${A_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL ${want_rc})
    message(FATAL_ERROR "${name}: exit code ${rc}, expected ${want_rc}\n${o}\n${e}")
  endif()
  string(STRIP "${e}" e)
  # Brackets group list elements in CMake and ';' separates them; messages have both.
  string(REPLACE ";" "," flat "${e}")
  string(REPLACE "[" "<" flat "${flat}")
  string(REPLACE "]" ">" flat "${flat}")
  string(REPLACE "\n" ";" lines "${flat}")
  list(LENGTH lines n)
  list(LENGTH A_LINES want_n)
  if(NOT n EQUAL want_n)
    message(FATAL_ERROR "${name}: ${n} line(s) on stderr, expected ${want_n}:\n${e}")
  endif()
  set(k 0)
  foreach(want IN LISTS A_LINES)
    list(GET lines ${k} line)
    string(REPLACE ";" "," want "${want}")
    string(REPLACE "[" "<" want "${want}")
    string(REPLACE "]" ">" want "${want}")
    string(FIND "${line}" "${want}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: stderr line ${k} (from 0) does not mention '${want}':\n${e}")
    endif()
    math(EXPR k "${k} + 1")
  endforeach()
  foreach(want IN LISTS A_ALSO)
    string(FIND "${o}${e}" "${want}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: the output does not mention '${want}':\nstdout: ${o}\nstderr: ${e}")
    endif()
  endforeach()
  message(STATUS "${name}: ${o}${e}")
endfunction()

set(C ${WORK_DIR}/three_problems.yaml)
file(WRITE ${C} "vehicle:\n  dt: 0\n  m_u: -3\nreward:\n  k1: -1\n")
expect_lines(three_problems 2
  LINES "auvplan check-config: ${C}:3:8: vehicle.m_u: must be > 0, got -3"
        "auvplan check-config: ${C}:2:7: vehicle.dt: must be in (0, 1> s, got 0"
        "auvplan check-config: ${C}:5:7: reward.k1: must be >= 0, got -1"
  COMMAND check-config ${C})

set(DATA ${SOURCE_DIR}/tests/cli/data)
expect_lines(experiment_valid 0 ALSO "valid experiment file: 2 method(s) x 1 scenario(s) x 2 seed(s)"
  COMMAND check-config ${DATA}/tiny_experiment.yaml)

# An experiment with a bad override: named at the override's key in the experiment file.
file(READ ${DATA}/tiny_experiment.yaml exp)
string(REPLACE "base_config: tiny_train.yaml" "base_config: ${DATA}/tiny_train.yaml" exp "${exp}")
string(REPLACE "../../../configs/" "${SOURCE_DIR}/configs/" exp "${exp}")
string(REPLACE "overrides: {reward: {avoidance: parallax_hv}}" "overrides: {reward: {avoidance: parallax_hv, k1: -1}}" exp "${exp}")
string(REPLACE "seeds: 2" "seeds: 0" exp "${exp}")
set(E ${WORK_DIR}/bad_experiment.yaml)
file(WRITE ${E} "${exp}")
expect_lines(experiment_two_problems 2
  LINES "${E}:7:8: seeds: must be in [1, 1000], got 0"
        "${E}:16:"
  ALSO "methods[0].overrides.reward.k1: must be >= 0"
  COMMAND check-config ${E})
