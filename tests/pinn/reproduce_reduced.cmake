# Runs `trustfly reproduce table-3.3 --reduced` and checks its outputs exist and say REDUCED.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TRUSTFLY} reproduce table-3.3 --reduced --flight-scale 0.3
                        --datasets ${SOURCE_DIR}/configs/datasets --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "trustfly reproduce failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "REDUCED")
  message(FATAL_ERROR "the reduced table is not flagged REDUCED")
endif()
foreach(f table-3.3.txt table-3.3-seeds.csv epoch-times.txt fig-3.2-cce-labels-d1.png fig-3.8-cce-dnn-d1.png
          fig-3.8-cce-pinn-d1.png d1.csv d2.csv d3.csv)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "missing output ${OUT}/${f}")
  endif()
endforeach()
file(STRINGS ${OUT}/table-3.3-seeds.csv rows)
list(LENGTH rows n)
# header + model 1 once + 13 learned models x 2 seeds
if(NOT n EQUAL 28)
  message(FATAL_ERROR "expected 28 lines in table-3.3-seeds.csv, got ${n}")
endif()
