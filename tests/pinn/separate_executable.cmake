# trustfly links no libtorch; trustfly model train --kind dnn|pinn and trustfly reproduce
# exec trustfly-pinn (found beside trustfly or in the build tree) with their arguments.
execute_process(COMMAND ldd ${TRUSTFLY} RESULT_VARIABLE rc OUTPUT_VARIABLE libs)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${TRUSTFLY} failed (${rc})")
endif()
if(libs MATCHES "torch|c10")
  message(FATAL_ERROR "trustfly links libtorch:\n${libs}")
endif()
execute_process(COMMAND ldd ${TRUSTFLY_PINN} OUTPUT_VARIABLE pinn_libs)
if(NOT pinn_libs MATCHES "libtorch")
  message(FATAL_ERROR "trustfly-pinn does not link libtorch (is this the right binary?):\n${pinn_libs}")
endif()

# The PINN's options (--lambda) come from trustfly-pinn's parser.
execute_process(COMMAND ${TRUSTFLY} model train --kind pinn --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--lambda" OR NOT out MATCHES "--sharpness")
  message(FATAL_ERROR "trustfly model train --kind pinn --help (${rc}) did not show the PINN options:\n${out}\n${err}")
endif()
execute_process(COMMAND ${TRUSTFLY} reproduce --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--reduced" OR NOT out MATCHES "table-3.3")
  message(FATAL_ERROR "trustfly reproduce --help (${rc}) did not show trustfly-pinn's options:\n${out}\n${err}")
endif()
# A bad option is reported by trustfly-pinn with a non-zero exit.
execute_process(COMMAND ${TRUSTFLY} model train --kind dnn --data /nonexistent.csv RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "nonexistent")
  message(FATAL_ERROR "a missing --data file was not reported (${rc}):\n${out}\n${err}")
endif()
# The fnn kind stays inside trustfly (no torch): its help names --log.
execute_process(COMMAND ${TRUSTFLY} model train --kind fnn --help RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--log")
  message(FATAL_ERROR "trustfly model train --kind fnn --help (${rc}):\n${out}")
endif()
