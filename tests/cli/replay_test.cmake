# auvplan replay on the README's main job: the simulated paper demo replays
# from its CSV and metadata alone, draws its figure, and a tampered CSV, a
# missing or a broken metadata file are refused with the documented exit codes.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(EP ${WORK_DIR}/episodes/paper_sim.csv)
set(META ${WORK_DIR}/episodes/paper_sim.meta.yaml)

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

# Simulate writes the metadata beside the CSV.
expect(simulate CODE 0 STREAM o EXPECT "paper_sim.meta.yaml" COMMAND simulate --config ${SOURCE_DIR}/configs/paper.yaml
  --scenario ${SOURCE_DIR}/configs/scenarios/paper_sim.yaml
  --actions ${SOURCE_DIR}/configs/actions/paper_sim_demo.csv --out ${EP})
if(NOT EXISTS ${META})
  message(FATAL_ERROR "simulate wrote no ${META}")
endif()

# It replays exactly, and draws the Fig. 9 page into a folder that does not exist yet.
set(PNG ${WORK_DIR}/figures/new/paper_sim.png)
expect(replay CODE 0 STREAM o EXPECT "ended by reached_target; largest deviation 0; reproduces; wrote ${PNG}"
  COMMAND replay --episode ${EP} --png ${PNG})
file(SIZE ${PNG} png_size)
file(READ ${PNG} magic LIMIT 8 HEX)
if(png_size LESS 10000 OR NOT magic STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "not a PNG of a figure: ${PNG} (${png_size} bytes, starts ${magic})")
endif()

# A prefix of an episode is an episode: its first 21 rows replay, and make a short video.
file(STRINGS ${EP} lines)
list(SUBLIST lines 0 22 head)
list(JOIN head "\n" text)
file(WRITE ${WORK_DIR}/prefix.csv "${text}\n")
configure_file(${META} ${WORK_DIR}/prefix.meta.yaml COPYONLY)
expect(prefix_video CODE 0 STREAM o
  EXPECT "replay: 20 steps, ended by the last action; largest deviation 0; reproduces; wrote"
  COMMAND replay --episode ${WORK_DIR}/prefix.csv --video ${WORK_DIR}/video/prefix.avi)
if(NOT EXISTS ${WORK_DIR}/video/prefix.avi)
  message(FATAL_ERROR "no video written")
endif()

# Tamper with the x of row 5 (line 7: the header is line 1, row 0 line 2).
list(GET lines 6 row5)
string(REPLACE "," ";" cells "${row5}")
list(GET cells 2 x5)
list(REMOVE_AT cells 2)
if(x5 STREQUAL "0.5")
  list(INSERT cells 2 "0.25")
else()
  list(INSERT cells 2 "0.5")
endif()
list(JOIN cells "," row5)
list(REMOVE_AT lines 6)
list(INSERT lines 6 "${row5}")
list(JOIN lines "\n" text)
file(WRITE ${WORK_DIR}/tampered.csv "${text}\n")
configure_file(${META} ${WORK_DIR}/tampered.meta.yaml COPYONLY)
expect(tampered CODE 1 STREAM e EXPECT "tampered.csv: does not reproduce: largest deviation "
  "in x at row 5 (tolerance 1e-09)" COMMAND replay --episode ${WORK_DIR}/tampered.csv)

# No metadata beside the CSV: bad input, naming the file it looked for.
configure_file(${EP} ${WORK_DIR}/lonely.csv COPYONLY)
expect(missing_meta CODE 2 STREAM e EXPECT "lonely.meta.yaml: no such file" COMMAND replay --episode ${WORK_DIR}/lonely.csv)

# A broken format line: bad input at its file:line:col.
file(READ ${META} meta)
string(REPLACE "format: auvplan-episode/1" "format: auvplan-episode/x" meta "${meta}")
file(WRITE ${WORK_DIR}/broken.meta.yaml "${meta}")
expect(broken_meta CODE 2 STREAM e
  EXPECT "broken.meta.yaml:3:9: format: is 'auvplan-episode/x'; expected auvplan-episode/1"
  COMMAND replay --episode ${EP} --meta ${WORK_DIR}/broken.meta.yaml)

# Bad flags.
expect(bad_tolerance CODE 2 STREAM e EXPECT "--tolerance: must be >= 0" COMMAND replay --episode ${EP} --tolerance -1)
expect(bad_video CODE 2 STREAM e EXPECT "expected .mp4 or .avi" COMMAND replay --episode ${EP} --video ${WORK_DIR}/v.gif)
expect(missing_csv CODE 2 STREAM e EXPECT "no/such.csv" COMMAND replay --episode ${WORK_DIR}/no/such.csv --meta ${META})
