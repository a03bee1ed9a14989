# The alarms panel over a temporary production database, without one, and over a failing one.
deltapick_add_test(NAME test_alarms_panel SOURCES test_alarms_panel.cpp
                   LIBS deltapick::ui LABELS gui TIMEOUT 60)
