# docs/API.md must be what `hoplab --dump-api` prints: the reference is generated from the specs,
# so a change of an option, default, rule or doc that is not regenerated fails here.
# Regenerate: build/src/cli/hoplab --dump-api > docs/API.md
execute_process(COMMAND ${HOPLAB} --dump-api OUTPUT_VARIABLE generated RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "hoplab --dump-api exited with ${status}")
endif()
file(READ ${EXPECTED} committed)
if(NOT generated STREQUAL committed)
  file(WRITE ${OUT} "${generated}")
  message(FATAL_ERROR "docs/API.md differs from hoplab --dump-api (written to ${OUT}); "
                      "regenerate it: hoplab --dump-api > docs/API.md")
endif()
