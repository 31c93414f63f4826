# slambook2 ch5 intrinsics (from the book's code)
fx: 518.0
fy: 519.0
cx: 325.5
cy: 253.5
depth_scale: 1000
