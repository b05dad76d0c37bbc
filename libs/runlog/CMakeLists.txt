# The one reader and the one writer of trustfly's MCAP run logs (the logger's format):
# channels and schemas, the "trustfly_run" metadata, the embedded run's writer, the
# reader back into sim::StepRecord rows and its views for training and analysis.
trustfly_library(NAME runlog
  SOURCES src/description.cpp src/channels.cpp src/writer.cpp src/reader.cpp src/training_log.cpp src/analysis_log.cpp
  DEPS trustfly::bridge trustfly::dds trustfly::sim trustfly::scenario trustfly::mcap trustfly::analysis
  PRIVATE_DEPS trustfly::idl_text)
