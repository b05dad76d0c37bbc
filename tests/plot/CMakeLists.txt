trustfly_test(NAME plot_test SOURCES plot_test.cpp DEPS trustfly::plot)
