# Shared by the CLI test scripts.
# expect(name CODE c STREAM o|e EXPECT substrings... [COMMAND_PREFIX wrapper...] COMMAND args...):
# runs the CLI (under the wrapper, e.g. flock, when given),
# checks the exit code, that the stream contains every substring and, on failure,
# that stderr is one line.
function(expect name)
  cmake_parse_arguments(PARSE_ARGV 1 A "" "CODE;STREAM" "EXPECT;COMMAND_PREFIX;COMMAND")
  execute_process(COMMAND ${A_COMMAND_PREFIX} ${CLI} ${A_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL ${A_CODE})
    message(FATAL_ERROR "${name}: exit code ${rc}, expected ${A_CODE}\n${o}\n${e}")
  endif()
  foreach(want IN LISTS A_EXPECT)
    string(FIND "${${A_STREAM}}" "${want}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: the output does not mention '${want}':\nstdout: ${o}\nstderr: ${e}")
    endif()
  endforeach()
  if(NOT A_CODE EQUAL 0)
    string(STRIP "${e}" e1)
    string(FIND "${e1}" "\n" nl)
    if(NOT nl EQUAL -1)
      message(FATAL_ERROR "${name}: more than one line on stderr:\n${e}")
    endif()
  endif()
  message(STATUS "${name}: ${o}${e}")
endfunction()
