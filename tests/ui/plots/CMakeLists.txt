# The telemetry plot panel on a TelemetryBuffer fed synthetic samples (no controller, no devices).
deltapick_add_test(NAME test_telemetry_plots SOURCES test_telemetry_plots.cpp
                   LIBS deltapick::ui LABELS gui TIMEOUT 60)
