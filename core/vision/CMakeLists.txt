# core/vision: cameras (real, recorded and the virtual rig's rendered camera), the capture thread, colour
# part detection (the paper's reference pipeline and the fast one), overlay drawing, the calibration chain
# pixel → belt → robot, and conveyor tracking. Links OpenCV, Eigen and Qt Core only (no Widgets).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d videoio imgcodecs)
# Imported targets are directory-scoped; every consumer of deltapick::vision (tests, bench) must see them.
foreach(cv_target opencv_core opencv_imgproc opencv_calib3d opencv_videoio opencv_imgcodecs)
  if(TARGET ${cv_target})
    set_target_properties(${cv_target} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()

deltapick_add_core_library(vision
  SOURCES
    frame.h
    camera_source.h camera_source.cpp
    opencv_camera.h opencv_camera.cpp
    image_folder_camera.h image_folder_camera.cpp
    camera_model.h camera_model.cpp
    render_scene.h
    scene_renderer.h scene_renderer.cpp
    scene_generator.h scene_generator.cpp
    rendered_camera.h rendered_camera.cpp
    latest_frame_buffer.h latest_frame_buffer.cpp
    capture_worker.h capture_worker.cpp
    detection_types.h detection_types.cpp
    detector_params_io.h detector_params_io.cpp
    detector_settings.h detector_settings.cpp
    frame_check.h frame_check.cpp
    contour_measure.h contour_measure.cpp
    detector_paper.h detector_paper.cpp
    colour_lut.h colour_lut.cpp
    detector_fast.h detector_fast.cpp
    overlay.h overlay.cpp
    localiser.h localiser.cpp
    calibration/chessboard.h calibration/chessboard.cpp
    calibration/intrinsics.h calibration/intrinsics.cpp
    calibration/belt_plane.h calibration/belt_plane.cpp
    calibration/belt_motion.h calibration/belt_motion.cpp
    calibration/belt_mapping.h calibration/belt_mapping.cpp
    calibration/registration.h calibration/registration.cpp
    calibration/validation_report.h calibration/validation_report.cpp
    calibration/calibration_json.h calibration/calibration_json.cpp
    calibration/calibration_store.h calibration/calibration_store.cpp
    calibration/virtual_calibration.h calibration/virtual_calibration.cpp
    tracking/conveyor_estimator.h tracking/conveyor_estimator.cpp
    tracking/track.h tracking/track.cpp
    tracking/tracker.h tracking/tracker.cpp
    vision_worker.h vision_worker.cpp
  LINKS
    opencv_core opencv_imgproc opencv_calib3d opencv_videoio opencv_imgcodecs
    Eigen3::Eigen deltapick::files Qt6::Core)
