# Vision tests: rendered scenes with known poses, seeded; each runs in well under 15 s.
foreach(name detector_paper detector_fast rendered_camera calibration localisation bad_frames capture_worker
             tracker detector_params camera_sources)
  deltapick_add_test(NAME test_vision_${name} SOURCES test_${name}.cpp vision_test_support.h
                     LIBS deltapick::vision LABELS unit TIMEOUT 60)
endforeach()
