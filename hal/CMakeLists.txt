# The HAL: interfaces only. Backends live in sim/ and hal/pi/, hal/remote/.
otslam_library(otslam_hal
  SOURCES status.cc drive.cc registry.cc
  PUBLIC_LINK opencv_core)

otslam_test(hal_test SOURCES status_test.cc registry_test.cc LINK otslam_hal)
