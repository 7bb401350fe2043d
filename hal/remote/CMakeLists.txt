# The robot protocol (docs/robot-protocol.md): robotd's servers, which put any backend on the
# network, and the `remote` backend, which is a hal::Robot over that protocol. Linked only by the
# tools. Tests run robotd and the remote backend against each other over loopback, on the Pi
# backend with its fake GPIO and on the simulator.
otslam_library(otslam_remote
  SOURCES protocol.cc socket.cc robot_session.cc robot_server.cc request_channel.cc
    remote_robot.cc
  PUBLIC_LINK otslam_hal otslam_core)

if(OTSLAM_BUILD_TESTS)
  otslam_test(remote_test
    SOURCES protocol_test.cc robot_session_test.cc request_channel_test.cc remote_robot_test.cc
    LINK otslam_remote otslam_pi otslam_pi_fakes otslam_test_support)
  if(TARGET otslam_sim)
    otslam_test(remote_sim_test SOURCES remote_sim_test.cc LINK otslam_remote otslam_sim)
  endif()
endif()
