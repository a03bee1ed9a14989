# Teach tests: the teach file (round trip, every broken-file case, atomic saving) and the program
# runner on a fake host (order of calls, step mode, stop, failures, wait timing). Pure, fast.
deltapick_add_test(NAME test_teach_file SOURCES test_teach_file.cpp LIBS deltapick::teach LABELS unit TIMEOUT 30)
deltapick_add_test(NAME test_program_runner SOURCES test_program_runner.cpp LIBS deltapick::teach LABELS unit TIMEOUT 30)
