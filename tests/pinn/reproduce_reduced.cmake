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
# --from-seeds: the run's seeds file summarised again gives the run's table and findings
# digit for digit (everything below the heading).
execute_process(COMMAND ${TRUSTFLY} reproduce table-3.3 --from-seeds ${OUT}/table-3.3-seeds.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE again ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "trustfly reproduce --from-seeds failed (${rc}): ${err}")
endif()
file(READ ${OUT}/table-3.3.txt table)
string(FIND "${table}" "data id" at)
string(SUBSTRING "${table}" ${at} -1 table_body)
string(FIND "${again}" "data id" at)
string(SUBSTRING "${again}" ${at} -1 again_body)
if(NOT table_body STREQUAL again_body)
  message(FATAL_ERROR "--from-seeds differs from the run's table:\n${again_body}\nvs\n${table_body}")
endif()
if(NOT again MATCHES "\\[(holds|DOES NOT HOLD|undecided)\\] PINN \\(model 8\\) beats DNN \\(model 7\\) in \\|dy\\|")
  message(FATAL_ERROR "--from-seeds printed no model 8 vs 7 finding:\n${again}")
endif()
# A file that is not a seeds file: refused, naming the file and what was expected.
execute_process(COMMAND ${TRUSTFLY} reproduce table-3.3 --from-seeds ${OUT}/d1.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "d1.csv:1: expected the header")
  message(FATAL_ERROR "--from-seeds on a data table: rc ${rc}, stderr: ${err}")
endif()
# Each data set's statistics carry the linearised model's |dy| on the full-data test split
# (the basis of the "10x below (3.2)" ratio on D2 and D3, where the grid has no model 1).
foreach(d d1 d2 d3)
  file(READ ${OUT}/${d}.info.txt info)
  if(NOT info MATCHES "linearized_model_test_split_mean_abs_error 0\\.[0-9]+")
    message(FATAL_ERROR "${d}.info.txt has no linearized_model_test_split_mean_abs_error:\n${info}")
  endif()
endforeach()
