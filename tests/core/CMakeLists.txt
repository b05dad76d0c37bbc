# placeholder: tests for core
