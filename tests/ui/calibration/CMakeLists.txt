# The calibration wizard driven through its five pages offscreen, against commissionVirtualCell.
deltapick_add_test(NAME test_calibration_wizard SOURCES test_calibration_wizard.cpp
                   LIBS deltapick::ui LABELS gui TIMEOUT 60)
