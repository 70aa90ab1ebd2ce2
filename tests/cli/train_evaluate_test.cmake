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

# A folder another process holds (flock(1) on its lock file) is refused, nothing written.
set(HELD ${WORK_DIR}/held)
file(MAKE_DIRECTORY ${HELD})
expect(train_held CODE 2 STREAM e EXPECT "in use by another process" COMMAND_PREFIX flock ${HELD}/.lock
  COMMAND train --config ${CONFIG} --out ${HELD})
if(EXISTS ${HELD}/config.yaml)
  message(FATAL_ERROR "train into a held folder wrote ${HELD}/config.yaml")
endif()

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
# An output folder that cannot be made is refused before the evaluation, not after it.
file(WRITE ${WORK_DIR}/a_file "")
expect(unwritable_out CODE 2 STREAM e EXPECT "a_file/out: cannot create the directory" COMMAND evaluate
  --policy ${RUN}/policy.auvpol --scenario ${SCENARIO} --episodes 100000 --out ${WORK_DIR}/a_file/out)
# A path the system refuses outright (a name over 255 bytes): one line naming it, exit 2.
string(REPEAT "x" 300 long_name)
expect(name_too_long CODE 2 STREAM e EXPECT "File name too long" COMMAND evaluate
  --policy ${WORK_DIR}/${long_name}/policy.auvpol --scenario ${SCENARIO})
# Validation: a run with train.eval_every_episodes keeps policy_best.auvpol, and
# evaluate takes the run folder with --which best|final.
set(VALIDATED ${WORK_DIR}/validated)
execute_process(COMMAND bash -c "sed -e 's|^scenario: .*|scenario: ${SCENARIO}|' -e 's|^train:|train:\\n  eval_every_episodes: 2\\n  eval_episodes: 2|' '${CONFIG}' > '${WORK_DIR}/validated.yaml'")
expect(train_validated CODE 0 STREAM o EXPECT "best on validation" COMMAND train --config
  ${WORK_DIR}/validated.yaml --out ${VALIDATED})
if(NOT EXISTS ${VALIDATED}/policy_best.auvpol)
  message(FATAL_ERROR "a validated run wrote no policy_best.auvpol")
endif()
expect(evaluate_best CODE 0 STREAM o EXPECT "evaluate: wrote" COMMAND evaluate --policy ${VALIDATED}
  --which best --scenario ${SCENARIO} --out ${WORK_DIR}/eval_best)
expect(evaluate_folder_final CODE 0 STREAM o EXPECT "evaluate: wrote" COMMAND evaluate --policy ${VALIDATED}
  --scenario ${SCENARIO} --out ${WORK_DIR}/eval_final)
expect(which_other CODE 2 STREAM e EXPECT "--which" COMMAND evaluate --policy ${VALIDATED} --which newest
  --scenario ${SCENARIO} --out ${WORK_DIR}/eval_other)
expect(cameras_other CODE 2 STREAM e EXPECT "--cameras" COMMAND evaluate --policy ${VALIDATED}
  --cameras photos --scenario ${SCENARIO} --out ${WORK_DIR}/eval_cameras)
expect(evaluate_rendered CODE 0 STREAM o EXPECT "evaluate: wrote" COMMAND evaluate --policy ${VALIDATED}
  --cameras rendered --scenario ${SCENARIO} --out ${WORK_DIR}/eval_rendered)
file(READ ${WORK_DIR}/eval_rendered/metrics.json rendered_json)
if(NOT rendered_json MATCHES "\"cameras\": \"rendered\"")
  message(FATAL_ERROR "evaluate --cameras rendered: metrics.json does not say so")
endif()
expect(evaluate_shapes CODE 0 STREAM o EXPECT "evaluate: wrote" COMMAND evaluate --policy ${VALIDATED}
  --cameras rendered --parallax-model shapes --scenario ${SCENARIO} --out ${WORK_DIR}/eval_shapes)
file(READ ${WORK_DIR}/eval_shapes/metrics.json shapes_json)
if(NOT shapes_json MATCHES "\"parallax_model\": \"shapes\"")
  message(FATAL_ERROR "evaluate --parallax-model shapes: metrics.json does not say so")
endif()
expect(parallax_model_other CODE 2 STREAM e EXPECT "--parallax-model" COMMAND evaluate --policy
  ${VALIDATED} --parallax-model blobs --scenario ${SCENARIO} --out ${WORK_DIR}/eval_model)
# The two pairs on two threads: the same metrics.json byte for byte; three threads refused.
expect(evaluate_rendered_threads CODE 0 STREAM o EXPECT "evaluate: wrote" COMMAND evaluate --policy
  ${VALIDATED} --cameras rendered --camera-threads 2 --scenario ${SCENARIO} --out
  ${WORK_DIR}/eval_rendered_threads)
file(READ ${WORK_DIR}/eval_rendered_threads/metrics.json threads_json)
if(NOT threads_json STREQUAL rendered_json)
  message(FATAL_ERROR "evaluate --camera-threads 2: metrics.json differs from one thread's")
endif()
expect(camera_threads_three CODE 2 STREAM e EXPECT "--camera-threads" COMMAND evaluate --policy
  ${VALIDATED} --cameras rendered --camera-threads 3 --scenario ${SCENARIO} --out
  ${WORK_DIR}/eval_threads_three)
# Its episodes replay as they ran: the metadata carries the rendered cameras and the water.
expect(replay_rendered CODE 0 STREAM o EXPECT "largest deviation 0; reproduces" COMMAND replay
  --episode ${WORK_DIR}/eval_rendered/episodes/episode_000.csv)
expect(which_with_file CODE 2 STREAM e EXPECT "--which: applies to a run folder" COMMAND evaluate --policy
  ${RUN}/policy.auvpol --which best --scenario ${SCENARIO} --out ${WORK_DIR}/eval_file)
expect(best_missing CODE 2 STREAM e EXPECT "eval_every_episodes: 0" COMMAND evaluate --policy ${RUN}
  --which best --scenario ${SCENARIO} --out ${WORK_DIR}/eval_missing)
foreach(d eval_other eval_file eval_missing eval_threads_three)
  if(EXISTS ${WORK_DIR}/${d})
    message(FATAL_ERROR "a refused evaluate wrote ${WORK_DIR}/${d}")
  endif()
endforeach()
execute_process(COMMAND bash -c "sed -e 's|^scenario: .*|scenario: ${SCENARIO}|' -e 's|^train:|train:\\n  eval_every_episodes: -1|' '${CONFIG}' > '${WORK_DIR}/negative_eval.yaml'")
expect(negative_eval CODE 2 STREAM e EXPECT "train.eval_every_episodes" ">= 0" COMMAND train --config
  ${WORK_DIR}/negative_eval.yaml --out ${WORK_DIR}/negative_eval)
if(EXISTS ${WORK_DIR}/negative_eval)
  message(FATAL_ERROR "a refused train wrote ${WORK_DIR}/negative_eval")
endif()

expect(resume_nothing CODE 2 STREAM e EXPECT "no checkpoint to resume from" COMMAND train --config ${CONFIG}
  --out ${WORK_DIR}/empty --resume)
