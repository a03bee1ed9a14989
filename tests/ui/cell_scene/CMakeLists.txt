# The Cell page's robot/cell view: drawing from pushed-in data (no devices), and the tracker → scene
# part transform.
deltapick_add_test(NAME test_cell_scene_view SOURCES test_cell_scene_view.cpp ../gui_test_util.h
                   LIBS deltapick::ui LABELS gui TIMEOUT 30)
