# tether run's picture options end to end: --snapshot twice gives the same
# bytes at the size asked; --film writes a sheet; without Mesa's EGL the
# command fails with a message, not a crash.
#   cmake -DTETHER=... -DSOURCE=... -DOUT=dir -P cli_pictures.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(run expect_status)
  execute_process(COMMAND ${TETHER} run ${ARGN} WORKING_DIRECTORY ${SOURCE}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status STREQUAL expect_status)
    message(FATAL_ERROR "tether run ${ARGN}: status ${status}, expected ${expect_status}\n${out}${err}")
  endif()
  set(stderr "${err}" PARENT_SCOPE)
endfunction()

# A PNG's width and height are the first two big-endian words of IHDR, at byte 16.
function(expect_png file width height)
  file(READ ${file} head LIMIT 24 HEX)
  string(SUBSTRING "${head}" 0 16 signature)
  string(SUBSTRING "${head}" 32 8 w)
  string(SUBSTRING "${head}" 40 8 h)
  math(EXPR w "0x${w}")
  math(EXPR h "0x${h}")
  if(NOT signature STREQUAL "89504e470d0a1a0a" OR NOT w EQUAL width OR NOT h EQUAL height)
    message(FATAL_ERROR "${file}: signature ${signature}, ${w}x${h}; expected a ${width}x${height} PNG")
  endif()
endfunction()

run(0 scripts/cloth.lua --steps 30 --snapshot ${OUT}/a.png --size 320x180)
run(0 scripts/cloth.lua --steps 30 --snapshot ${OUT}/b.png --size 320x180)
expect_png(${OUT}/a.png 320 180)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a.png ${OUT}/b.png RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "the same scene gave different snapshots: ${OUT}/a.png, ${OUT}/b.png")
endif()

run(0 scripts/cloth.lua --steps 0 --snapshot ${OUT}/default.png)
expect_png(${OUT}/default.png 960 540)

run(0 scripts/drop_cloth.lua --steps 40 --film ${OUT}/film.png --every 10 --size 640x360)
expect_png(${OUT}/film.png 640 360)

run(2 scripts/cloth.lua --every 10)
if(NOT stderr MATCHES "--every needs --film")
  message(FATAL_ERROR "--every without --film: ${stderr}")
endif()
run(1 scripts/cloth.lua --steps 1 --snapshot ${OUT}/no/such/dir/x.png)
if(NOT stderr MATCHES "cannot write '.*no/such/dir/x.png': No such file or directory")
  message(FATAL_ERROR "unwritable snapshot: ${stderr}")
endif()

# No EGL vendor library: what a machine without Mesa's EGL looks like to libglvnd.
set(ENV{__EGL_VENDOR_LIBRARY_FILENAMES} /nonexistent/vendor.json)
run(1 scripts/cloth.lua --steps 1 --snapshot ${OUT}/none.png)
if(NOT stderr MATCHES "no OpenGL: EGL has no surfaceless display \\(Mesa's EGL, Debian package libegl-mesa0, is needed\\)")
  message(FATAL_ERROR "without EGL: ${stderr}")
endif()
