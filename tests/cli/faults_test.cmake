# Faults. SIGKILL at 20 random moments of a training run, each followed by a restart (with --resume
# once a checkpoint exists). SIGKILL gives the process no chance to clean up, so a kill may
# land in the middle of a log, checkpoint or snapshot write. The finished run's policy must
# equal an uninterrupted run's bit for bit, and no temporary may be left behind.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(CONFIG ${SOURCE_DIR}/tests/cli/data/tiny_train.yaml)
set(EPISODES 1000)
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

execute_process(COMMAND date +%s%N OUTPUT_VARIABLE straight_start OUTPUT_STRIP_TRAILING_WHITESPACE)
expect(straight CODE 0 STREAM o EXPECT "train: ${EPISODES} episodes" COMMAND train --config ${CONFIG}
  --out ${WORK_DIR}/straight --episodes ${EPISODES})
execute_process(COMMAND date +%s%N OUTPUT_VARIABLE straight_end OUTPUT_STRIP_TRAILING_WHITESPACE)
# The uninterrupted run's wall time, ms: the kills below come after 1% to 4.5% of it each, so
# twenty of them cannot finish the run on any machine (a fixed 0.1-1 s did on a fast one).
math(EXPR straight_ms "(${straight_end} - ${straight_start}) / 1000000")

# Resumes the run in `dir` to the end; its policy must be the uninterrupted run's, byte for byte.
function(finish_like_straight name dir what)
  expect(${name} CODE 0 STREAM o EXPECT "train: ${EPISODES} episodes" COMMAND train --config ${CONFIG}
    --out ${dir} --episodes ${EPISODES} --resume)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/straight/policy.auvpol
    ${dir}/policy.auvpol RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${what}, the policy differs from the uninterrupted run's")
  endif()
endfunction()

set(KILLED ${WORK_DIR}/killed)
execute_process(COMMAND bash -c "
RANDOM=11; kills=0; resumed=0
while [ $kills -lt 20 ] && [ ! -e '${KILLED}/policy.auvpol' ]; do
  flag=; if [ -e '${KILLED}/checkpoint.ckpt' ]; then flag=--resume; resumed=$((resumed+1)); fi
  '${CLI}' train --config '${CONFIG}' --out '${KILLED}' --episodes ${EPISODES} $flag > /dev/null 2>&1 &
  pid=$!
  t=$(( ${straight_ms} * (RANDOM % 36 + 10) / 1000 )); sleep $((t / 1000)).$(printf %03d $((t % 1000)))
  if kill -KILL $pid 2>/dev/null; then kills=$((kills+1)); fi
  wait $pid 2>/dev/null
done
echo kills=$kills resumed=$resumed"
  OUTPUT_VARIABLE kill_out)
message(STATUS "kill loop: ${kill_out}")
if(NOT kill_out MATCHES "kills=20 ")
  message(FATAL_ERROR "expected 20 kills before the run finished: ${kill_out}")
endif()
if(EXISTS ${KILLED}/policy.auvpol)
  message(FATAL_ERROR "the run finished under the kills; nothing left to resume")
endif()
finish_like_straight(killed_finish ${KILLED} "after 20 kills and resumes")
file(GLOB_RECURSE leftovers ${KILLED}/*.tmp.*)
if(leftovers)
  message(FATAL_ERROR "temporaries left behind: ${leftovers}")
endif()

# SIGTERM and SIGINT, 10 of each at random moments of a started run (once its first progress
# line is out, so the handlers are in: before main() the default action is all a program
# has, and nothing is written then). The first signal asks the run to stop, which writes a
# checkpoint; a second one 1-9 ms later lands while that checkpoint (or a periodic one, every
# 2 episodes) is being written. Each stop must exit 130 with its "interrupted" line and leave
# no temporary; the run then resumes to the uninterrupted run's policy.
foreach(sig TERM INT)
  set(STOPPED ${WORK_DIR}/stopped_${sig})
  execute_process(COMMAND bash -c "
RANDOM=7; stops=0; bad=
while [ $stops -lt 10 ] && [ ! -e '${STOPPED}/policy.auvpol' ]; do
  flag=; if [ -e '${STOPPED}/checkpoint.ckpt' ]; then flag=--resume; fi
  '${CLI}' train --config '${CONFIG}' --out '${STOPPED}' --episodes ${EPISODES} --print-every 1 $flag > '${STOPPED}.out' 2>&1 &
  pid=$!
  for i in $(seq 3000); do grep -q '^episode' '${STOPPED}.out' && break; sleep 0.01; done
  sleep 0.$((RANDOM % 5))$((RANDOM % 10))
  kill -${sig} $pid 2>/dev/null && sleep 0.00$((RANDOM % 9 + 1)) && kill -${sig} $pid 2>/dev/null
  wait $pid; rc=$?
  if [ -e '${STOPPED}/policy.auvpol' ]; then break; fi
  stops=$((stops+1))
  if [ $rc -ne 130 ] || ! grep -q 'train: interrupted' '${STOPPED}.out'; then bad=\"$bad rc=$rc\"; fi
  if ls '${STOPPED}'/*.tmp.* > /dev/null 2>&1; then bad=\"$bad temporaries\"; fi
done
echo stops=$stops bad=$bad"
    OUTPUT_VARIABLE stop_out)
  message(STATUS "SIG${sig} loop: ${stop_out}")
  if(NOT stop_out MATCHES "stops=10 bad=\n")
    message(FATAL_ERROR "SIG${sig}: expected 10 clean stops (exit 130, no temporaries): ${stop_out}")
  endif()
  finish_like_straight(stopped_${sig}_finish ${STOPPED} "after 10 SIG${sig} stops and resumes")
endforeach()

# A full disk, as RLIMIT_FSIZE (ulimit -f, 1 KiB blocks) makes it with SIGXFSZ ignored: the
# checkpoint outgrows 100 KiB after a few dozen episodes and its write fails with EFBIG. The
# error names the file and the reason on one line, exit 2; the last good checkpoint survives,
# and resuming it without the limit ends on the uninterrupted run's policy.
set(FULL ${WORK_DIR}/full)
expect(full_start CODE 0 STREAM o EXPECT "train: 4 episodes" COMMAND train --config ${CONFIG} --out ${FULL})
execute_process(COMMAND bash -c "trap '' XFSZ; ulimit -f 100; exec '${CLI}' train --config '${CONFIG}' \
--out '${FULL}' --episodes ${EPISODES} --resume"
  RESULT_VARIABLE full_rc OUTPUT_VARIABLE full_out ERROR_VARIABLE full_err)
string(STRIP "${full_err}" full_err)
if(NOT full_rc EQUAL 2 OR NOT full_err MATCHES "checkpoint.ckpt: write failed \\(File too large\\)"
   OR full_err MATCHES "\n")
  message(FATAL_ERROR "a full disk: expected exit 2 and one line naming checkpoint.ckpt and "
                      "'File too large', got ${full_rc}:\n${full_err}")
endif()
message(STATUS "full disk: ${full_err}")
file(GLOB_RECURSE full_leftovers ${FULL}/*.tmp.*)
if(full_leftovers)
  message(FATAL_ERROR "the failed write left ${full_leftovers}")
endif()
finish_like_straight(full_finish ${FULL} "resumed after the full disk")
