sim: {}
mission: {type: explore, explore: {end: {loop_evasions: 2}}}
expect: {min_markers: 3, max_extent_error: 0.05}
