#!/usr/bin/python3
"""Writes the tiny ONNX segmentation models the tests run (docs/segmentation.md).

Each model is a 1x1 convolution from the three colour channels to four class scores, so the
labels of a known colour image are exact: class 0 scores the model's first input channel, class
1 the second, class 2 the third, class 3 a constant 0.5 (black and dark pixels). The models are
committed, so the tests need no onnx; this script rewrites them (needs Debian's python3-onnx,
run with /usr/bin/python3), and `--check` verifies the committed files are what it writes:
exit 0 when they are, 1 when not, 77 (a skipped test) when onnx is not installed.

  colour_classes.onnx       1x3x24x32 in, 1x4x24x32 scores out (NCHW)
  colour_classes_nhwc.onnx  the same, its scores transposed to 1x24x32x4 (NHWC)
  colour_classes_half.onnx  the same with a 2x2 max pool: 1x4x12x16 out (a coarser output)
"""
import argparse
import pathlib
import sys

try:
    import onnx
    from onnx import TensorProto, helper
except ImportError:
    print("make_models.py: python3-onnx is not installed (apt-get install python3-onnx)", file=sys.stderr)
    sys.exit(77)

HERE = pathlib.Path(__file__).resolve().parent
HEIGHT, WIDTH, CLASSES = 24, 32, 4
# Fixed versions, so that any onnx release writes the same bytes (and OpenCV 4.6 reads them).
IR_VERSION, OPSET = 7, 11


def colour_conv():
    """Class k's score is input channel k for k < 3; class 3's is the constant 0.5."""
    weights = [0.0] * (CLASSES * 3)
    for k in range(3):
        weights[k * 3 + k] = 1.0
    bias = [0.0, 0.0, 0.0, 0.5]
    w = helper.make_tensor("W", TensorProto.FLOAT, [CLASSES, 3, 1, 1], weights)
    b = helper.make_tensor("B", TensorProto.FLOAT, [CLASSES], bias)
    node = helper.make_node("Conv", ["input", "W", "B"], ["scores"], kernel_shape=[1, 1], name="conv")
    return [node], [w, b]


def model(name, nodes, inits, output, output_shape):
    graph = helper.make_graph(
        nodes, name, [helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, 3, HEIGHT, WIDTH])],
        [helper.make_tensor_value_info(output, TensorProto.FLOAT, output_shape)], initializer=inits)
    m = helper.make_model(graph, producer_name="lintel make_models.py", producer_version="1",
                          opset_imports=[helper.make_opsetid("", OPSET)])
    m.ir_version = IR_VERSION
    onnx.checker.check_model(m)
    return m


def models():
    conv, inits = colour_conv()
    nchw = model("colour_classes", conv, inits, "scores", [1, CLASSES, HEIGHT, WIDTH])
    conv, inits = colour_conv()
    transpose = helper.make_node("Transpose", ["scores"], ["scores_nhwc"], perm=[0, 2, 3, 1], name="to_nhwc")
    nhwc = model("colour_classes_nhwc", conv + [transpose], inits, "scores_nhwc", [1, HEIGHT, WIDTH, CLASSES])
    conv, inits = colour_conv()
    pool = helper.make_node("MaxPool", ["scores"], ["scores_half"], kernel_shape=[2, 2], strides=[2, 2], name="pool")
    half = model("colour_classes_half", conv + [pool], inits, "scores_half", [1, CLASSES, HEIGHT // 2, WIDTH // 2])
    return {"colour_classes.onnx": nchw, "colour_classes_nhwc.onnx": nhwc, "colour_classes_half.onnx": half}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="compare with the committed files, write nothing")
    args = parser.parse_args()
    stale = []
    for name, m in models().items():
        data = m.SerializeToString()
        path = HERE / name
        if args.check:
            if not path.is_file() or path.read_bytes() != data:
                stale.append(name)
        else:
            path.write_bytes(data)
            print(f"wrote {path} ({len(data)} bytes)")
    if stale:
        print("make_models.py: not what this script writes (run it and commit): " + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
