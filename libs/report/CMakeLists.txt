# What `trustfly report` and `trustfly analyze` write from a decoded run log: the
# figures (gnuplot scripts and PNGs), their CSVs, the ESP index and the HTML page.
trustfly_library(NAME report
  SOURCES src/esp.cpp src/figures.cpp src/html.cpp src/analysis_plot.cpp src/analysis_outputs.cpp src/fleet_overview.cpp
  DEPS trustfly::runlog trustfly::plot trustfly::analysis trustfly::tsne trustfly::esn trustfly::sim)
