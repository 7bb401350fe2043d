# The Raspberry Pi backend (otslam_pi): the K0073's motors, servos, ultrasonic and camera through
# libgpiod and libcamera (a module, loaded when the Pi camera is opened). Always compiled (CI has the headers and libraries, no Pi); only the
# tools link it. Tests run the drivers on a recording fake GPIO and a fake clock.
pkg_check_modules(GPIODCXX REQUIRED IMPORTED_TARGET libgpiodcxx)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod)
pkg_check_modules(LIBCAMERA REQUIRED IMPORTED_TARGET libcamera)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio)
find_package(Threads REQUIRED)

otslam_library(otslam_pi
  SOURCES
    monotonic_clock.cc pi_config.cc software_pwm.cc motor_board.cc watchdog.cc pi_drive.cc
    servo.cc ultrasonic.cc frame_convert.cc gpiod_lines.cc libcamera_camera.cc
    video_capture_camera.cc pi_robot.cc
  PUBLIC_LINK otslam_hal otslam_core
  PRIVATE_LINK PkgConfig::GPIODCXX PkgConfig::GPIOD opencv_imgproc Threads::Threads)
# libcamera (with LTTng, which starts threads of its own, GnuTLS, libdw: about 20 shared
# libraries) in a module, loaded when the Pi camera is opened (libcamera_api.h).
otslam_module(libcamera FOR otslam_pi SOURCES libcamera_module.cc
              LINK PkgConfig::LIBCAMERA opencv_core Threads::Threads)
# OpenCV's video I/O (GStreamer, FFmpeg: some 140 shared libraries) in a module of its own,
# loaded when a USB camera is opened (video_capture_api.h).
otslam_module(video_capture FOR otslam_pi SOURCES video_capture_module.cc
              LINK opencv_videoio opencv_core)

if(OTSLAM_BUILD_TESTS)
  otslam_library(otslam_pi_fakes SOURCES testing/fake_gpio.cc testing/fake_pi.cc PUBLIC_LINK otslam_pi)
  otslam_test(pi_test
    SOURCES pi_config_test.cc motor_board_test.cc pi_drive_test.cc servo_test.cc
            ultrasonic_test.cc frame_convert_test.cc libcamera_camera_test.cc
    LINK otslam_pi otslam_pi_fakes)
  target_compile_definitions(pi_test PRIVATE OTSLAM_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
endif()
