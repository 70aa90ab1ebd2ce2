# The README's main job: simulate the paper scenario under the demo commands.
# The demo reaches the target with no collision; the log has one row per step.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
# A folder that does not exist yet, as on a fresh clone.
set(OUT ${WORK_DIR}/new/folder/paper_sim.csv)
execute_process(COMMAND ${CLI} simulate --config ${SOURCE_DIR}/configs/paper.yaml
  --scenario ${SOURCE_DIR}/configs/scenarios/paper_sim.yaml
  --actions ${SOURCE_DIR}/configs/actions/paper_sim_demo.csv --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate failed (${rc}):\n${o}\n${e}")
endif()
string(FIND "${o}" "ended by reached_target" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the demo did not reach the target:\n${o}")
endif()
file(STRINGS ${OUT} lines)
list(GET lines 0 header)
string(FIND "${header}" "k,t,x,y,z,psi,u,v,w,r,tau_cmd_u" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "unexpected header: ${header}")
endif()
message(STATUS "${o}")
