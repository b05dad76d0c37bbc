# libs/pinn: schedule, loss, CCE, linearised model, training (libtorch, CPU, seeded).
trustfly_test(NAME pinn_test SOURCES pinn_test.cpp DEPS trustfly::pinn LABELS pinn TIMEOUT 600)
