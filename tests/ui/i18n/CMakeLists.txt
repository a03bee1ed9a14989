# The window's languages (English, Persian right to left) from the compiled translations.
deltapick_add_test(NAME test_language SOURCES test_language.cpp LIBS deltapick::ui LABELS gui TIMEOUT 30)
