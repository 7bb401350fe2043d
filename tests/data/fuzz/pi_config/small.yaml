gpio: {chip: gpiochip0, active_low: [5]}
pan: {line: 4, initial_deg: 10}
camera: {source: none, width: 320, height: 240}
ultrasonic: {readings: 5, gap_ms: 20}
