%YAML:1.0
--mera_matrifficients: !!opencv-matrix {rows: 5, cols: 1, dt: d, : ta: [0, 0, AMLcamera_