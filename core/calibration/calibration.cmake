# Sources of this module (owned by its module; included from core/CMakeLists.txt).
target_sources(specscan_core PRIVATE
  calibration/board_internal.h
  calibration/calibration_board.h
  calibration/calibration_board.cpp
  calibration/calibration_dataset.h
  calibration/calibration_dataset.cpp
  calibration/camera_calibration.h
  calibration/camera_calibration.cpp
  calibration/camera_intrinsics.h
  calibration/camera_intrinsics.cpp
  calibration/hand_eye.h
  calibration/hand_eye.cpp
  calibration/line_camera_mount.h
  calibration/line_camera_mount.cpp
  calibration/synthetic_calibration.h
  calibration/synthetic_calibration.cpp
)
