# MCAP (https://mcap.dev/spec) writer, reader, validator and crash recovery. Pure C++ file
# I/O: no DDS, no clocks, no threads; the logger and `trustfly log` build on it.
trustfly_library(NAME mcap
  SOURCES src/crc32.cpp src/byte_io.cpp src/writer.cpp src/record_codec.cpp src/reader.cpp src/scan.cpp src/file_source.cpp
          src/recover.cpp)
target_sources(trustfly_mcap PRIVATE src/log_time_order.cpp)  # log-time merge of chunks (replay)
