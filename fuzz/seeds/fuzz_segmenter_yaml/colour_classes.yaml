# The tiny test model of make_models.py (docs/segmentation.md): class k scores the model's input
# channel k (k < 3), class 3 scores a constant 0.5, so pure red, green and blue pixels are exact.
model: colour_classes.onnx
input_width: 32
input_height: 24
channel_order: RGB
mean: [0, 0, 0]
scale: 0.00392156862745098  # 1 / 255: channels in 0..1
output_layout: nchw
num_classes: 4
class_names: [red, green, blue, dark]
classes:
  red: wall
  green: floor
  blue: door
  dark: other
