# Fuzz targets of every reader of outside input (docs/FUZZING.md). Each is one program; with
# AUVPLAN_FUZZ=ON it is a libFuzzer binary, otherwise replay_main.cpp drives it, and ctest
# replays its seed corpus (the shipped files plus corpus/<target>/, which keeps every
# input a finding was fixed for) with seeded mutations, label unit.
set(AUVPLAN_FUZZ_MUTATIONS 400 CACHE STRING "Seeded mutations per corpus input in the fuzz.* tests")

add_library(auvplan_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(auvplan_fuzz_support PUBLIC auvplan)
target_include_directories(auvplan_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
auvplan_set_warnings(auvplan_fuzz_support)

# auvplan_fuzz_target(NAME [SLOW] CORPUS...): tests/fuzz/fuzz_NAME.cpp, replayed over the
# CORPUS files and folders (relative to the source tree) and corpus/NAME. SLOW: a target
# whose every input loads several files (an experiment) gets a tenth of the mutations.
function(auvplan_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SLOW" "" "")
  set(mutations ${AUVPLAN_FUZZ_MUTATIONS})
  if(arg_SLOW)
    math(EXPR mutations "${mutations} / 10")
  endif()
  set(exe fuzz_${name})
  add_executable(${exe} fuzz_${name}.cpp)
  target_link_libraries(${exe} PRIVATE auvplan_fuzz_support)
  target_compile_definitions(${exe} PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  auvplan_set_warnings(${exe})
  if(AUVPLAN_FUZZ)
    target_compile_options(${exe} PRIVATE -fsanitize=fuzzer)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${exe} PRIVATE replay_main.cpp)
  endif()
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  foreach(c IN LISTS arg_UNPARSED_ARGUMENTS)
    list(APPEND corpus ${PROJECT_SOURCE_DIR}/${c})
  endforeach()
  if(NOT AUVPLAN_FUZZ)
    add_test(NAME fuzz.${name}
      COMMAND ${exe} -mutations=${mutations} -seed=1 ${corpus})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS unit TIMEOUT 600 COST 10
      # Under ASan, an allocation above the cap is a finding, as libFuzzer's -malloc_limit_mb.
      ENVIRONMENT "ASAN_OPTIONS=max_allocation_size_mb=1024:allocator_may_return_null=0:detect_leaks=1:abort_on_error=1")
  endif()
endfunction()

auvplan_fuzz_target(config configs/general.yaml configs/paper.yaml configs/paper_dqn.yaml
  configs/paper_literal.yaml configs/paper_qlearning.yaml tests/data/format_v3/ddpg.yaml
  tests/data/format_v3/dqn.yaml tests/data/format_v3/qlearning.yaml)
auvplan_fuzz_target(scenario configs/scenarios)
auvplan_fuzz_target(experiment SLOW configs/experiments)
auvplan_fuzz_target(episode_meta)
auvplan_fuzz_target(csv configs/actions docs/results/fig09_main/results.csv
  docs/results/fig13_discrete/results.csv tests/data/format_v3/ddpg/train_log.csv
  tests/data/format_v3/dqn/train_log.csv)
auvplan_fuzz_target(policy data/paper_policy.auvpol data/general_policy.auvpol
  tests/data/format_v3/ddpg/policy.auvpol tests/data/format_v3/dqn/policy.auvpol
  tests/data/format_v3/qlearning/policy.auvpol)
auvplan_fuzz_target(checkpoint tests/data/format_v3/ddpg/checkpoint.ckpt
  tests/data/format_v3/dqn/checkpoint.ckpt tests/data/format_v3/qlearning/checkpoint.ckpt)
auvplan_fuzz_target(camera tests/data/perception/camera.yaml)
auvplan_fuzz_target(picture SLOW tests/data/perception/fig16_left.png tests/data/perception/huge_header.png
  tests/data/perception/damaged.png tests/data/perception/truncated.png)
