# auvplan render and auvplan parallax: the paper's Fig. 16 pair gives its printed angles from
# the pictures alone; rendered pictures go back through parallax; and bad input (missing or
# unreadable pictures, pictures of another size than the camera file's, a camera file without
# intrinsics, a pose outside the bounds) gives exit code 2, one line, and writes nothing.
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(D ${SOURCE_DIR}/tests/data/perception)
set(S ${SOURCE_DIR}/configs/scenarios/paper_sim.yaml)

# Sec. IV-B: theta_A = 94.7, theta_B = 74.9, theta_H = 10.4 degrees (the signed angles give
# 94.69, 74.86 and 10.45 from the centres (278, 158) and (183, 205)).
expect(fig16 CODE 0 STREAM o
  EXPECT "1 matched" "A centre (278.0, 158.0) px" "B centre (183.0, 205.0) px"
         "theta_A = 94.69 deg" "theta_B = 74.86 deg" "theta_H = 10.45 deg"
  COMMAND parallax --left ${D}/fig16_left.png --right ${D}/fig16_right.png --camera ${D}/camera.yaml)

expect(render CODE 0 STREAM o EXPECT "pictures of cameras A, B, C, D"
  COMMAND render --scenario ${S} --pose 2,6,-2,0 --out ${WORK_DIR}/view)
foreach(f A B C D A_labels B_labels C_labels D_labels)
  if(NOT EXISTS ${WORK_DIR}/view/${f}.png)
    message(FATAL_ERROR "render wrote no ${f}.png")
  endif()
endforeach()
set(V ${WORK_DIR}/view)
expect(rendered_parallax CODE 0 STREAM o EXPECT "horizontal pair:" "vertical pair:" "theta_H = "
  COMMAND parallax --left ${V}/A.png --right ${V}/B.png --up ${V}/C.png --down ${V}/D.png
          --camera ${D}/camera.yaml --rectified)

# A camera file of half the size renders 320 x 240 pictures, which the 640 x 480 file refuses.
file(READ ${D}/camera.yaml cam)
string(REPLACE "image_width: 640" "image_width: 320" small "${cam}")
string(REPLACE "image_height: 480" "image_height: 240" small "${small}")
string(REPLACE "320., 0., 505., 240." "160., 0., 505., 120." small "${small}")
file(WRITE ${WORK_DIR}/small.yaml "${small}")
expect(render_small CODE 0 STREAM o EXPECT "320 x 240 px pictures"
  COMMAND render --scenario ${S} --pose 2,6,-2,0 --camera ${WORK_DIR}/small.yaml --out ${WORK_DIR}/small)
expect(other_size CODE 2 STREAM e EXPECT "camera B's picture is 320 x 240 px" "640 x 480"
  COMMAND parallax --left ${V}/A.png --right ${WORK_DIR}/small/B.png --camera ${D}/camera.yaml)

expect(missing_picture CODE 2 STREAM e EXPECT "${WORK_DIR}/nothing.png"
  COMMAND parallax --left ${WORK_DIR}/nothing.png --right ${V}/B.png --camera ${D}/camera.yaml)
expect(not_a_picture CODE 2 STREAM e EXPECT "${S}: not a PNG picture"
  COMMAND parallax --left ${S} --right ${V}/B.png --camera ${D}/camera.yaml)
expect(folder_picture CODE 2 STREAM e EXPECT "${WORK_DIR}"
  COMMAND parallax --left ${WORK_DIR} --right ${V}/B.png --camera ${D}/camera.yaml)
expect(damaged_picture CODE 2 STREAM e EXPECT "damaged.png: not a valid PNG: the CRC of its IDAT chunk does not match"
  COMMAND parallax --left ${D}/damaged.png --right ${V}/B.png --camera ${D}/camera.yaml)
expect(truncated_picture CODE 2 STREAM e EXPECT "truncated.png: not a valid PNG:"
  COMMAND parallax --left ${D}/truncated.png --right ${V}/B.png --camera ${D}/camera.yaml)
# A PNG header declaring 100000 x 100000 pixels is refused before anything is decoded.
expect(huge_picture CODE 2 STREAM e EXPECT "declares 100000 x 100000 pixels"
  COMMAND parallax --left ${D}/huge_header.png --right ${V}/B.png --camera ${D}/camera.yaml)

string(REGEX REPLACE "camera_matrix:[^]]*]" "" no_k "${cam}")
file(WRITE ${WORK_DIR}/no_intrinsics.yaml "${no_k}")
expect(no_intrinsics CODE 2 STREAM e EXPECT "no_intrinsics.yaml:" "camera_matrix: is missing; expected an !!opencv-matrix"
  COMMAND parallax --left ${V}/A.png --right ${V}/B.png --camera ${WORK_DIR}/no_intrinsics.yaml)
string(REPLACE "505., 0., 320., 0., 505." "505., 0., 320., 0., 520." stretched "${cam}")
file(WRITE ${WORK_DIR}/stretched.yaml "${stretched}")
expect(non_square CODE 2 STREAM e EXPECT "stretched.yaml:" "camera_matrix: has fx = 505" "square pixels"
  COMMAND parallax --left ${V}/A.png --right ${V}/B.png --camera ${WORK_DIR}/stretched.yaml)
file(WRITE ${WORK_DIR}/garbage.yaml "%YAML:1.0\n---\nimage_width: [\n")
expect(garbage_camera CODE 2 STREAM e EXPECT "garbage.yaml:" "YAML syntax error"
  COMMAND parallax --left ${V}/A.png --right ${V}/B.png --camera ${WORK_DIR}/garbage.yaml)
file(WRITE ${WORK_DIR}/plain.yaml "image_width: 640\n")
expect(no_height CODE 2 STREAM e EXPECT "plain.yaml:" "image_height: is missing"
  COMMAND parallax --left ${V}/A.png --right ${V}/B.png --camera ${WORK_DIR}/plain.yaml)
expect(up_without_down CODE 2 STREAM e EXPECT "--down"
  COMMAND parallax --left ${V}/A.png --right ${V}/B.png --up ${V}/C.png --camera ${D}/camera.yaml)

expect(outside CODE 2 STREAM e EXPECT "outside the scenario's bounds"
  COMMAND render --scenario ${S} --pose 50,0,-2,0 --out ${WORK_DIR}/outside)
expect(pose_count CODE 2 STREAM e EXPECT "--pose"
  COMMAND render --scenario ${S} --pose 1,2,3 --out ${WORK_DIR}/outside)
if(EXISTS ${WORK_DIR}/outside)
  message(FATAL_ERROR "a refused render wrote ${WORK_DIR}/outside")
endif()

# perception-accuracy: a short measurement writes its table; the two sources exclude each other.
expect(accuracy CODE 0 STREAM o EXPECT "attenuation x1.000: 3 poses" "attenuation x2.000: 3 poses"
       "|theta_H error| median" "missed: merged into another solid" "(by obstacle: "
  COMMAND perception-accuracy --scenario ${S} --poses 3 --attenuation-scale 1,2
          --out ${WORK_DIR}/accuracy.csv)
file(STRINGS ${WORK_DIR}/accuracy.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "accuracy.csv has ${n} lines; expected the header and two rows")
endif()
# Two scales or more: the figures of detection and error against the attenuation, beside it.
foreach(figure accuracy_detection.png accuracy_detection.svg accuracy_error.png accuracy_error.svg)
  if(NOT EXISTS ${WORK_DIR}/${figure})
    message(FATAL_ERROR "perception-accuracy wrote no ${figure}")
  endif()
endforeach()
file(READ ${WORK_DIR}/accuracy_detection.png magic LIMIT 8 HEX)
if(NOT magic STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "accuracy_detection.png is not a PNG (${magic})")
endif()
file(READ ${WORK_DIR}/accuracy_error.svg svg)
if(NOT svg MATCHES "<svg" OR NOT svg MATCHES "95th percentile")
  message(FATAL_ERROR "accuracy_error.svg is not the error figure")
endif()
expect(accuracy_two_sources CODE 2 STREAM e EXPECT "exactly one of --scenario FILE and --generator CONFIG"
  COMMAND perception-accuracy --scenario ${S} --generator ${SOURCE_DIR}/configs/general.yaml)
expect(accuracy_no_generator CODE 2 STREAM e EXPECT "paper.yaml: generator: missing"
  COMMAND perception-accuracy --generator ${SOURCE_DIR}/configs/paper.yaml --poses 2)
expect(accuracy_zero_poses CODE 2 STREAM e EXPECT "--poses"
  COMMAND perception-accuracy --scenario ${S} --poses 0)
# The renderer's labels for blobs: every visible obstacle found, none falsely.
expect(accuracy_labels CODE 0 STREAM o EXPECT "found 100.000%" "pictures with a false detection 0.000%"
       "against the points both pictures show theta_H"
  COMMAND perception-accuracy --scenario ${S} --poses 3 --segmentation labels)
# The shapes model fits every matched window sample it can, and says of how many it could.
expect(accuracy_shapes CODE 0 STREAM o EXPECT "inside the window theta_H"
  COMMAND perception-accuracy --scenario ${S} --poses 3 --parallax-model shapes)
expect(accuracy_bad_model CODE 2 STREAM e EXPECT "--parallax-model"
  COMMAND perception-accuracy --scenario ${S} --poses 3 --parallax-model blobs)
expect(accuracy_bad_segmentation CODE 2 STREAM e EXPECT "--segmentation"
  COMMAND perception-accuracy --scenario ${S} --poses 3 --segmentation truth)
