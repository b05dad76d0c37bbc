# Figures as gnuplot scripts (2-D/3-D lines, multi-series, stacked panels) and CSV
# tables they read. No DDS; `trustfly report` and `trustfly analyze` render through it.
trustfly_library(NAME plot SOURCES src/table.cpp src/gnuplot.cpp)
