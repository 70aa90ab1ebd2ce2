# auvplan train / evaluate / replay end to end on a tiny config: the run folder,
# the refusal to overwrite it, SIGINT writing a checkpoint that --resume finishes
# into the same policy as an uninterrupted run, evaluate's files, and refusals of
# damaged policy files and bad flags (one line on stderr, exit 2).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(CONFIG ${SOURCE_DIR}/tests/cli/data/tiny_train.yaml)
set(SCENARIO ${SOURCE_DIR}/configs/scenarios/paper_sim.yaml)

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

# A straight run writes the whole folder.
set(RUN ${WORK_DIR}/straight)
expect(train CODE 0 STREAM o EXPECT "episode 4/4" "train: 4 episodes" COMMAND train --config ${CONFIG} --out ${RUN}
  --print-every 1)
foreach(f config.yaml scenario.yaml train_log.csv checkpoint.ckpt policy.auvpol learning_curve.png)
  if(NOT EXISTS ${RUN}/${f})
    message(FATAL_ERROR "train wrote no ${RUN}/${f}")
  endif()
endforeach()
file(STRINGS ${RUN}/train_log.csv log_lines)
list(LENGTH log_lines n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "train_log.csv has ${n} lines, expected a header and 4 episodes")
endif()
expect(train_again CODE 2 STREAM e EXPECT "holds a training run already" COMMAND train --config ${CONFIG} --out ${RUN})

# The saved config is itself a config to train from.
expect(check_saved CODE 0 STREAM o EXPECT "actor_hidden: [16, 16]" COMMAND check-config ${RUN}/config.yaml)

# SIGINT in the middle of a longer run writes a checkpoint and exits 130; --resume
# finishes it into the policy an uninterrupted run of the same length writes.
set(LONG ${WORK_DIR}/long)
set(LONG_INT ${WORK_DIR}/long_interrupted)
expect(train_long CODE 0 STREAM o EXPECT "train: 200 episodes" COMMAND train --config ${CONFIG} --out ${LONG}
  --episodes 200)
execute_process(COMMAND bash -c "'${CLI}' train --config '${CONFIG}' --out '${LONG_INT}' --episodes 200 --print-every 1 > '${WORK_DIR}/int.out' 2>&1 & pid=$!; \
for i in $(seq 1 600); do if grep -q 'episode 3/' '${WORK_DIR}/int.out' 2>/dev/null; then break; fi; sleep 0.05; done; \
kill -INT $pid; wait $pid; echo rc=$?"
  OUTPUT_VARIABLE int_out RESULT_VARIABLE int_rc)
file(READ ${WORK_DIR}/int.out int_log)
if(NOT int_out MATCHES "rc=130" OR NOT int_log MATCHES "interrupted")
  message(FATAL_ERROR "SIGINT: expected exit 130 and an 'interrupted' line, got ${int_out}\n${int_log}")
endif()
if(NOT EXISTS ${LONG_INT}/checkpoint.ckpt OR EXISTS ${LONG_INT}/policy.auvpol)
  message(FATAL_ERROR "SIGINT: expected a checkpoint and no final policy in ${LONG_INT}")
endif()
expect(resume CODE 0 STREAM o EXPECT "train: 200 episodes" COMMAND train --config ${CONFIG} --out ${LONG_INT}
  --episodes 200 --resume)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${LONG}/policy.auvpol ${LONG_INT}/policy.auvpol
  RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the interrupted and resumed run's policy differs from the uninterrupted run's")
endif()
expect(resume_other_config CODE 2 STREAM e EXPECT "written with another config" COMMAND train --config ${CONFIG}
  --out ${LONG_INT} --episodes 200 --seed 4 --resume)
# A larger budget extends a finished run: 200 + 20 episodes.
expect(extend CODE 0 STREAM o EXPECT "train: 220 episodes" COMMAND train --config ${CONFIG} --out ${LONG_INT}
  --episodes 220 --resume)

# Evaluate writes metrics.json, the episode logs with their metadata, and a table;
# the logged episode replays exactly.
set(EVAL ${WORK_DIR}/eval)
expect(evaluate CODE 0 STREAM o EXPECT "success" "evaluate: wrote" COMMAND evaluate --policy ${RUN}/policy.auvpol
  --scenario ${SCENARIO} --episodes 2 --seed 5 --out ${EVAL})
foreach(f metrics.json episodes/episode_000.csv episodes/episode_000.meta.yaml episodes/episode_001.csv)
  if(NOT EXISTS ${EVAL}/${f})
    message(FATAL_ERROR "evaluate wrote no ${EVAL}/${f}")
  endif()
endforeach()
file(READ ${EVAL}/metrics.json json)
string(JSON n_episodes LENGTH "${json}" episodes)
string(JSON energy GET "${json}" episodes 0 energy)
if(NOT n_episodes EQUAL 2 OR NOT energy GREATER 0)
  message(FATAL_ERROR "metrics.json: ${n_episodes} episodes, energy ${energy}")
endif()
expect(replay_evaluated CODE 0 STREAM o EXPECT "largest deviation 0; reproduces" COMMAND replay
  --episode ${EVAL}/episodes/episode_000.csv)

# Damaged or foreign policy files and bad flags: one line, exit 2.
file(SIZE ${RUN}/policy.auvpol policy_size)
math(EXPR half "${policy_size} / 2")
execute_process(COMMAND bash -c "head -c ${half} '${RUN}/policy.auvpol' > '${WORK_DIR}/truncated.auvpol'")
expect(truncated CODE 2 STREAM e EXPECT "truncated.auvpol" "truncated" COMMAND evaluate --policy
  ${WORK_DIR}/truncated.auvpol --scenario ${SCENARIO})
expect(checkpoint_as_policy CODE 2 STREAM e EXPECT "holds a checkpoint, expected a policy" COMMAND evaluate
  --policy ${RUN}/checkpoint.ckpt --scenario ${SCENARIO})
expect(no_policy CODE 2 STREAM e EXPECT "missing.auvpol" COMMAND evaluate --policy ${WORK_DIR}/missing.auvpol
  --scenario ${SCENARIO})
expect(both_sources CODE 2 STREAM e EXPECT "exactly one of --scenario" COMMAND evaluate --policy
  ${RUN}/policy.auvpol --scenario ${SCENARIO} --generator ${CONFIG})
expect(no_generator CODE 2 STREAM e EXPECT "generator: missing" COMMAND evaluate --policy ${RUN}/policy.auvpol
  --generator ${CONFIG})
expect(zero_episodes CODE 2 STREAM e EXPECT "--episodes" COMMAND evaluate --policy ${RUN}/policy.auvpol
  --scenario ${SCENARIO} --episodes 0)
expect(resume_nothing CODE 2 STREAM e EXPECT "no checkpoint to resume from" COMMAND train --config ${CONFIG}
  --out ${WORK_DIR}/empty --resume)
