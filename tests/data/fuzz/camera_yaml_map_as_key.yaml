!{}: 519.0
cx: 325.5
cy: 253.5
depth_scale