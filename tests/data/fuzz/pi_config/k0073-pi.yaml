# UCTRONICS K0073 on a Raspberry Pi 3 B+: pins and timings for `otslam ... --backend pi`.
# These are the values the backend uses when no file is given; copy and edit for another wiring.
# Lines are offsets on the GPIO chip = BCM numbers on a Pi. Sources: the vendor SDK
# (UCTRONICS_Smart_Robot_Car_RaspberryPi, C/src/motordriver.h and motordriver.c) for pins, the
# shift-register bits and the 100 Hz / 50 % PWM; the thesis (eq. 3.15) for the pan calibration.
# Nothing here has been checked on a real robot yet (README, "On the robot").
gpio:
  chip: gpiochip0          # a name, a /dev path or a label ("pinctrl-bcm2835")
  active_low: []           # lines whose logical level is inverted
drive:
  latch: 21                # 74HC595 latch, clock and data: the direction byte, MSB first
  clock: 20
  data: 16
  shift_edge_us: 1
  motors:                  # motors 1 and 3 are the left side, 2 and 4 the right
    - {name: M1, side: left,  enable: 5,  forward_bit: 3, backward_bit: 2}
    - {name: M2, side: right, enable: 6,  forward_bit: 4, backward_bit: 1}
    - {name: M3, side: left,  enable: 13, forward_bit: 5, backward_bit: 7}
    - {name: M4, side: right, enable: 19, forward_bit: 0, backward_bit: 6}
  pwm_hz: 100              # software PWM on the enable lines
  duty: 0.5                # speed of the timed primitives (0..1)
  max_primitive_s: 10      # longer primitives are refused
  watchdog_grace_ms: 50    # the watchdog stops the motors this long after a primitive's end
pan:
  line: 4
  centre_us: 1410          # thesis eq. 3.15: 400..2420 us, +-1010 us per 90 degrees
  us_per_90deg: 1010       # positive angle = left; negative here flips the sense
  min_us: 400
  max_us: 2420
  pulses: 3                # per angle change, one per period (the vendor's burst)
  period_ms: 25
  settle_ms: 300
  sysfs_pwm_chip: ""       # e.g. /sys/class/pwm/pwmchip0 with the pwm-gpio overlay
  sysfs_pwm_channel: 0
  initial_deg: 0
tilt:
  line: 25
  centre_us: 1410
  us_per_90deg: 1010
  min_us: 400
  max_us: 2420
  pulses: 3
  period_ms: 25
  settle_ms: 300
  sysfs_pwm_chip: ""
  sysfs_pwm_channel: 0
  initial_deg: 0           # level
ultrasonic:
  trigger: 26
  echo: 23
  trigger_us: 10
  cm_per_echo_us: 0.017    # vendor SDK
  readings: 3              # the median is reported
  echo_start_timeout_ms: 10
  max_range_m: 4.0         # a longer echo counts as none
  gap_ms: 60
camera:
  source: libcamera        # libcamera | video-capture | none
  device: 0                # libcamera: index in the camera list; video-capture: /dev/videoN
  width: 640
  height: 480
  colour: false            # false: 8-bit grey
  exposure_us: 0           # 0: automatic
  analogue_gain: 0         # 0: automatic
  timeout_s: 2
  flush_frames: 2
