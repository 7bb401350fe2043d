%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [300, 0, 160, 0, 300, 120, 0, 0, 1]}
distortion_coefficients: !!opencv-matrix {rows: 5, cols: 1, dt: d, data: [0, 0, 0, 0, 0]}
