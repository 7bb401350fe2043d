%YAML:1.0
---th: 320
ima-  00]}
