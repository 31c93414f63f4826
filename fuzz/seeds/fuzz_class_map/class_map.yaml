# label value: class
0: other
1: wall
2: floor
3: ceiling
12: door
13: window
