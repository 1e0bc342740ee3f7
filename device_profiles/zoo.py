"""Public architectures rebuilt as ONNX graphs with onnx.helper + numpy (no torch).
(Over 600 lines as one concern: one builder per architecture, each short, kept in one catalogue.)

The measurements database (device_profiles/measurements/) holds published on-device
latencies of public models; to cost those models the profiler needs their graphs, and
random weights do not change latency. Each builder here writes the deployed (inference)
form of the network: BatchNorm folded into the convolution before it (every deployment
compiler does this), dropout and auxiliary heads gone, the input normalisation of the
measured export (a Sub and a Div on the image) kept.

    from device_profiles.zoo import build, MODELS
    model = build("resnet18")                  # onnx.ModelProto, shape-only weights (costing)
    model = build("resnet18", weights=True)    # random float32 weights (runnable)

Weights: by default initialisers carry their shape and type but no data, so a 90 M
parameter network costs in milliseconds; `weights=True` fills them with random numbers
(onnxruntime can then run the graph).

Every builder follows the layer definition of the reference implementation named in
`MODELS[name]["reference"]` (the layer widths, kernels, strides and block counts are facts
of the published architecture, rebuilt here); `params` is the parameter count the model
should come out with, checked by the tests.
"""
from __future__ import annotations

import math

import numpy as np
import onnx
from onnx import TensorProto, helper

OPSET = 17


class Net:
    """A small graph builder that tracks (C, H, W) of every 4-D tensor."""

    def __init__(self, name: str, shape: tuple[int, ...], weights: bool = False, seed: int = 0,
                 normalize: bool = True):
        self.name, self.weights = name, weights
        self.rng = np.random.default_rng(seed)
        self.nodes, self.inits, self.shapes = [], [], {}
        self.params = 0
        self.bn = True  # convolutions carry a folded BatchNorm unless a builder says otherwise
        self._k = 0
        self.inputs = []
        x = self.add_input("image", shape)
        if normalize:  # torchvision-style (x - mean) / std on the image
            c = shape[1]
            x = self.op("Sub", [x, self.const((1, c, 1, 1))], self.shapes[x])
            x = self.op("Div", [x, self.const((1, c, 1, 1))], self.shapes[x])
        self.x0 = x

    # --- plumbing -------------------------------------------------------------------------
    def add_input(self, name: str, shape: tuple[int, ...]) -> str:
        """A float graph input of `shape` (batch first)."""
        self.inputs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, list(shape)))
        self.shapes[name] = tuple(shape[1:])
        return name

    def uid(self, prefix: str) -> str:
        self._k += 1
        return f"{prefix}_{self._k}"

    def const(self, shape, dtype=np.float32, value=None, count: bool = False) -> str:
        name = self.uid("w")
        shape = tuple(int(s) for s in shape)
        if count:
            self.params += int(math.prod(shape))
        if value is not None:
            self.inits.append(onnx.numpy_helper.from_array(np.asarray(value, dtype).reshape(shape), name))
        elif self.weights:
            scale = 1.0 / math.sqrt(max(1, math.prod(shape[1:]) if len(shape) > 1 else 1))
            arr = (self.rng.standard_normal(shape) * scale).astype(dtype) if shape else np.array(0.5, dtype)
            self.inits.append(onnx.numpy_helper.from_array(arr, name))
        else:
            t = TensorProto(name=name, data_type=helper.np_dtype_to_tensor_dtype(np.dtype(dtype)), dims=shape)
            t.data_location = TensorProto.EXTERNAL  # shape-only: no data, costing only
            e = t.external_data.add()
            e.key, e.value = "location", "shape-only-no-data"
            self.inits.append(t)
        return name

    def op(self, op_type: str, inputs: list[str], shape, **attrs) -> str:
        out = self.uid(op_type.lower())
        self.nodes.append(helper.make_node(op_type, inputs, [out], name=out, **attrs))
        self.shapes[out] = tuple(shape) if shape is not None else None
        return out

    def model(self, outputs: str | tuple[str, ...]) -> onnx.ModelProto:
        outs = [helper.make_tensor_value_info(o, TensorProto.FLOAT, [1, *self.shapes[o]] if self.shapes.get(o) is not None
                                              else None) for o in ((outputs,) if isinstance(outputs, str) else outputs)]
        g = helper.make_graph(self.nodes, self.name, self.inputs, outs, self.inits)
        m = helper.make_model(g, opset_imports=[helper.make_opsetid("", OPSET)], producer_name="device_profiles.zoo")
        m.ir_version = 8
        return m

    # --- layers ---------------------------------------------------------------------------
    def conv(self, x, cout, k, s=1, p=None, groups=1, act="relu", bias=True, dilation=1, bn=None) -> str:
        """bn: the bias is a folded BatchNorm (counted as its 2 x cout parameters, weight and
        bias, as the reference counts them); default self.bn."""
        c, h, w = self.shapes[x]
        kh, kw = (k, k) if isinstance(k, int) else k
        sh, sw = (s, s) if isinstance(s, int) else s
        if p is None:
            p = ((kh - 1) // 2 * dilation, (kw - 1) // 2 * dilation)
        p = (p, p) if isinstance(p, int) else p
        pads = list(p) + list(p) if len(p) == 2 else list(p)  # ONNX order: top, left, bottom, right
        ho = (h + pads[0] + pads[2] - dilation * (kh - 1) - 1) // sh + 1
        wo = (w + pads[1] + pads[3] - dilation * (kw - 1) - 1) // sw + 1
        ins = [x, self.const((cout, c // groups, kh, kw), count=True)]
        if bias:  # folded BatchNorm or a real bias
            ins.append(self.const((cout,), count=True))
            if self.bn if bn is None else bn:
                self.params += cout
        y = self.op("Conv", ins, (cout, ho, wo), kernel_shape=[kh, kw], strides=[sh, sw], pads=pads,
                    group=groups, dilations=[dilation, dilation])
        return self.act(y, act)

    def act(self, x, act):
        shp = self.shapes[x]
        if act in (None, "none", "linear"):
            return x
        if act == "relu":
            return self.op("Relu", [x], shp)
        if act == "relu6":
            return self.op("Clip", [x, self.const((), value=0.0), self.const((), value=6.0)], shp)
        if act == "hswish":
            return self.op("HardSwish", [x], shp)
        if act == "hsigmoid":
            return self.op("HardSigmoid", [x], shp, alpha=1.0 / 6, beta=0.5)
        if act == "sigmoid":
            return self.op("Sigmoid", [x], shp)
        if act == "prelu":  # a learned slope per channel
            return self.op("PRelu", [x, self.const((shp[0], 1, 1), count=True)], shp)
        if act == "silu":  # x * sigmoid(x), as exported
            return self.op("Mul", [x, self.op("Sigmoid", [x], shp)], shp)
        if act == "gelu":  # erf form, as exported at opset 17
            h = self.op("Div", [x, self.const((), value=math.sqrt(2.0))], shp)
            e = self.op("Add", [self.op("Erf", [h], shp), self.const((), value=1.0)], shp)
            return self.op("Mul", [self.op("Mul", [x, e], shp), self.const((), value=0.5)], shp)
        raise ValueError(f"unknown activation {act}")

    def pool(self, x, kind, k, s, p=0, ceil=False) -> str:
        c, h, w = self.shapes[x]
        rnd = math.ceil if ceil else math.floor
        ho = int(rnd((h + 2 * p - k) / s)) + 1
        wo = int(rnd((w + 2 * p - k) / s)) + 1
        if ceil:  # the last window must start inside the input (or its left padding)
            ho -= (ho - 1) * s >= h + p
            wo -= (wo - 1) * s >= w + p
        return self.op("MaxPool" if kind == "max" else "AveragePool", [x], (c, ho, wo), kernel_shape=[k, k],
                       strides=[s, s], pads=[p, p, p, p], ceil_mode=int(ceil))

    def gap(self, x) -> str:
        c = self.shapes[x][0]
        return self.op("GlobalAveragePool", [x], (c, 1, 1))

    def add(self, a, b) -> str:
        return self.op("Add", [a, b], self.shapes[a])

    def mul(self, a, b) -> str:
        return self.op("Mul", [a, b], self.shapes[a])

    def concat(self, xs) -> str:
        c = sum(self.shapes[x][0] for x in xs)
        return self.op("Concat", xs, (c, *self.shapes[xs[0]][1:]), axis=1)

    def flatten(self, x) -> str:
        return self.op("Flatten", [x], (int(math.prod(self.shapes[x])),), axis=1)

    def linear(self, x, cout, act=None, bias=True) -> str:
        """Gemm on a (1, C) tensor, MatMul (+ Add) on (1, T, C)."""
        shp = self.shapes[x]
        cin = shp[-1]
        if len(shp) == 1:
            ins = [x, self.const((cout, cin), count=True)] + ([self.const((cout,), count=True)] if bias else [])
            y = self.op("Gemm", ins, (cout,), transB=1)
        else:
            y = self.op("MatMul", [x, self.const((cin, cout), count=True)], (*shp[:-1], cout))
            if bias:
                y = self.op("Add", [y, self.const((cout,), count=True)], self.shapes[y])
        return self.act(y, act)

    def batchnorm(self, x) -> str:
        """An inference BatchNormalization left standing (its input feeds something else too, so
        it cannot fold into the producer): scale and shift counted, running statistics not."""
        c = self.shapes[x][0]
        ins = [x, self.const((c,), count=True), self.const((c,), count=True), self.const((c,), value=np.zeros(c)),
               self.const((c,), value=np.ones(c))]  # running mean and variance (a variance must be positive)
        return self.op("BatchNormalization", ins, self.shapes[x], epsilon=1e-3)

    def se(self, x, squeeze, act="relu", gate="sigmoid") -> str:
        """Squeeze-and-excitation: pool, 1x1 conv down (act), 1x1 conv up (gate), scale."""
        c = self.shapes[x][0]
        s = self.conv(self.gap(x), squeeze, 1, act=act, bn=False)
        s = self.conv(s, c, 1, act=gate, bn=False)
        return self.mul(x, s)

    def layernorm(self, x, axis=-1) -> str:
        c = self.shapes[x][axis]
        return self.op("LayerNormalization", [x, self.const((c,), count=True), self.const((c,), count=True)],
                       self.shapes[x], axis=axis, epsilon=1e-6)

    def transpose(self, x, perm) -> str:
        shp = (1, *self.shapes[x])
        return self.op("Transpose", [x], tuple(shp[p] for p in perm)[1:], perm=list(perm))

    def reshape(self, x, shape) -> str:
        return self.op("Reshape", [x, self.const((len(shape) + 1,), np.int64, value=[1, *shape])], tuple(shape))

    def classifier(self, x, classes=1000, hidden=(), act=None) -> str:
        y = self.flatten(self.gap(x)) if len(self.shapes[x]) == 3 else x
        for h in hidden:
            y = self.linear(y, h, act=act)
        return self.linear(y, classes)


def make_divisible(v: float, divisor: int = 8, min_value: int | None = None) -> int:
    min_value = min_value or divisor
    new = max(min_value, int(v + divisor / 2) // divisor * divisor)
    if new < 0.9 * v:
        new += divisor
    return new


# --- ResNet family (torchvision resnet.py: v1.5, stride on the 3x3) --------------------------
def resnet(n: Net, blocks, bottleneck: bool, groups: int = 1, width_per_group: int = 64,
           caffe: bool = False) -> str:
    """caffe=True: the Caffe ResNet of the ncnn benchmark (stride on the first 1x1 of a
    bottleneck, a projection shortcut on every stage's first block)."""
    x = n.conv(n.x0, 64, 7, 2, 3)
    x = n.pool(x, "max", 3, 2, 0 if caffe else 1, ceil=caffe)
    cin, exp = 64, 4 if bottleneck else 1
    for stage, (planes, count) in enumerate(zip((64, 128, 256, 512), blocks)):
        for b in range(count):
            s = 2 if stage > 0 and b == 0 else 1
            out = planes * exp
            short = x
            if b == 0 and (s != 1 or cin != out or caffe):
                short = n.conv(x, out, 1, s, 0, act=None)
            if bottleneck:
                width = int(planes * (width_per_group / 64.0)) * groups
                y = n.conv(x, width, 1, s if caffe else 1, 0)
                y = n.conv(y, width, 3, 1 if caffe else s, 1, groups=groups)
                y = n.conv(y, out, 1, 1, 0, act=None)
            else:
                y = n.conv(x, planes, 3, s, 1)
                y = n.conv(y, planes, 3, 1, 1, act=None)
            x = n.act(n.add(y, short), "relu")
            cin = out
    return n.classifier(x)


# --- MobileNets --------------------------------------------------------------------------------
def mobilenet_v1(n: Net) -> str:
    x = n.conv(n.x0, 32, 3, 2)
    for c, s in ((64, 1), (128, 2), (128, 1), (256, 2), (256, 1), (512, 2), (512, 1), (512, 1), (512, 1), (512, 1),
                 (512, 1), (1024, 2), (1024, 1)):
        x = n.conv(x, n.shapes[x][0], 3, s, groups=n.shapes[x][0])
        x = n.conv(x, c, 1, 1, 0)
    return n.classifier(x)


def mobilenet_v2(n: Net) -> str:
    x = n.conv(n.x0, 32, 3, 2, act="relu6")
    for t, c, reps, s in ((1, 16, 1, 1), (6, 24, 2, 2), (6, 32, 3, 2), (6, 64, 4, 2), (6, 96, 3, 1), (6, 160, 3, 2),
                          (6, 320, 1, 1)):
        for i in range(reps):
            stride, cin = (s if i == 0 else 1), n.shapes[x][0]
            y = n.conv(x, cin * t, 1, 1, 0, act="relu6") if t != 1 else x
            y = n.conv(y, cin * t, 3, stride, groups=cin * t, act="relu6")
            y = n.conv(y, c, 1, 1, 0, act=None)
            x = n.add(y, x) if stride == 1 and cin == c else y
    x = n.conv(x, 1280, 1, 1, 0, act="relu6")
    return n.classifier(x)


MBV3_LARGE = [(3, 16, 16, False, "relu", 1), (3, 64, 24, False, "relu", 2), (3, 72, 24, False, "relu", 1),
              (5, 72, 40, True, "relu", 2), (5, 120, 40, True, "relu", 1), (5, 120, 40, True, "relu", 1),
              (3, 240, 80, False, "hswish", 2), (3, 200, 80, False, "hswish", 1), (3, 184, 80, False, "hswish", 1),
              (3, 184, 80, False, "hswish", 1), (3, 480, 112, True, "hswish", 1), (3, 672, 112, True, "hswish", 1),
              (5, 672, 160, True, "hswish", 2), (5, 960, 160, True, "hswish", 1), (5, 960, 160, True, "hswish", 1)]
MBV3_SMALL = [(3, 16, 16, True, "relu", 2), (3, 72, 24, False, "relu", 2), (3, 88, 24, False, "relu", 1),
              (5, 96, 40, True, "hswish", 2), (5, 240, 40, True, "hswish", 1), (5, 240, 40, True, "hswish", 1),
              (5, 120, 48, True, "hswish", 1), (5, 144, 48, True, "hswish", 1), (5, 288, 96, True, "hswish", 2),
              (5, 576, 96, True, "hswish", 1), (5, 576, 96, True, "hswish", 1)]


def mobilenet_v3(n: Net, settings, last_conv: int, hidden: int) -> str:
    x = n.conv(n.x0, 16, 3, 2, act="hswish")
    for k, exp, out, use_se, act, s in settings:
        cin = n.shapes[x][0]
        y = n.conv(x, exp, 1, 1, 0, act=act) if exp != cin else x
        y = n.conv(y, exp, k, s, groups=exp, act=act)
        if use_se:
            y = n.se(y, make_divisible(exp // 4, 8), act="relu", gate="hsigmoid")
        y = n.conv(y, out, 1, 1, 0, act=None)
        x = n.add(y, x) if s == 1 and cin == out else y
    x = n.conv(x, last_conv, 1, 1, 0, act="hswish")
    return n.classifier(x, hidden=(hidden,), act="hswish")


# --- EfficientNet (torchvision efficientnet.py, B0-B7 scaling) ----------------------------------
EFFNET_B0 = [(1, 3, 1, 32, 16, 1), (6, 3, 2, 16, 24, 2), (6, 5, 2, 24, 40, 2), (6, 3, 2, 40, 80, 3),
             (6, 5, 1, 80, 112, 3), (6, 5, 2, 112, 192, 4), (6, 3, 1, 192, 320, 1)]


def efficientnet(n: Net, width: float, depth: float) -> str:
    def ch(c):
        return make_divisible(c * width, 8)

    x = n.conv(n.x0, ch(32), 3, 2, act="silu")
    for e, k, s, cin0, cout0, reps in EFFNET_B0:
        for i in range(math.ceil(reps * depth)):
            cin, cout, stride = n.shapes[x][0], ch(cout0), (s if i == 0 else 1)
            y = n.conv(x, cin * e, 1, 1, 0, act="silu") if e != 1 else x
            y = n.conv(y, cin * e, k, stride, groups=cin * e, act="silu")
            y = n.se(y, max(1, cin // 4), act="silu", gate="sigmoid")
            y = n.conv(y, cout, 1, 1, 0, act=None)
            x = n.add(y, x) if stride == 1 and cin == cout else y
    x = n.conv(x, 4 * ch(320), 1, 1, 0, act="silu")
    return n.classifier(x)


# (fused, expand, kernel, stride, in, out, layers) of torchvision's efficientnet_v2_s
EFFNET_V2_S = [(True, 1, 3, 1, 24, 24, 2), (True, 4, 3, 2, 24, 48, 4), (True, 4, 3, 2, 48, 64, 4),
               (False, 4, 3, 2, 64, 128, 6), (False, 6, 3, 1, 128, 160, 9), (False, 6, 3, 2, 160, 256, 15)]


def efficientnet_v2(n: Net, stages, last: int = 1280) -> str:
    """torchvision EfficientNetV2: Fused-MBConv (one full k x k conv instead of 1x1 +
    depthwise) in the early stages, MBConv with squeeze-excitation after."""
    x = n.conv(n.x0, stages[0][4], 3, 2, act="silu")
    for fused, e, k, s, _, cout, reps in stages:
        for i in range(reps):
            cin, stride = n.shapes[x][0], (s if i == 0 else 1)
            if fused:
                y = n.conv(x, cin * e, k, stride, act="silu")
                y = n.conv(y, cout, 1, 1, 0, act=None) if e != 1 else y
            else:
                y = n.conv(x, cin * e, 1, 1, 0, act="silu")
                y = n.conv(y, cin * e, k, stride, groups=cin * e, act="silu")
                y = n.se(y, max(1, cin // 4), act="silu", gate="sigmoid")
                y = n.conv(y, cout, 1, 1, 0, act=None)
            x = n.add(y, x) if stride == 1 and cin == cout else y
    return n.classifier(n.conv(x, last, 1, 1, 0, act="silu"))


# --- others ----------------------------------------------------------------------------------
def squeezenet1_1(n: Net) -> str:
    n.bn = False
    x = n.conv(n.x0, 64, 3, 2, 0)
    x = n.pool(x, "max", 3, 2, ceil=True)

    def fire(x, sq, e1, e3):
        s = n.conv(x, sq, 1, 1, 0)
        return n.concat([n.conv(s, e1, 1, 1, 0), n.conv(s, e3, 3, 1, 1)])

    x = fire(fire(x, 16, 64, 64), 16, 64, 64)
    x = n.pool(x, "max", 3, 2, ceil=True)
    x = fire(fire(x, 32, 128, 128), 32, 128, 128)
    x = n.pool(x, "max", 3, 2, ceil=True)
    for sq, e in ((48, 192), (48, 192), (64, 256), (64, 256)):
        x = fire(x, sq, e, e)
    x = n.conv(x, 1000, 1, 1, 0)
    return n.flatten(n.gap(x))


def googlenet(n: Net, caffe: bool = False) -> str:
    """torchvision GoogLeNet (3x3 in the third branch, no aux heads at inference); caffe=True:
    the original BVLC GoogLeNet (5x5 in the third branch, two LRNs) of the ncnn benchmark."""
    x = n.conv(n.x0, 64, 7, 2, 3)
    x = n.pool(x, "max", 3, 2, ceil=True)
    if caffe:
        x = n.op("LRN", [x], n.shapes[x], size=5, alpha=1e-4, beta=0.75)
    x = n.conv(x, 64, 1, 1, 0)
    x = n.conv(x, 192, 3, 1, 1)
    if caffe:
        x = n.op("LRN", [x], n.shapes[x], size=5, alpha=1e-4, beta=0.75)
    x = n.pool(x, "max", 3, 2, ceil=True)

    def inception(x, c1, c3r, c3, c5r, c5, pp):
        b1 = n.conv(x, c1, 1, 1, 0)
        b2 = n.conv(n.conv(x, c3r, 1, 1, 0), c3, 3, 1, 1)
        b3 = n.conv(n.conv(x, c5r, 1, 1, 0), c5, 5 if caffe else 3)
        b4 = n.conv(n.pool(x, "max", 3, 1, 1, ceil=True), pp, 1, 1, 0)
        return n.concat([b1, b2, b3, b4])

    x = inception(x, 64, 96, 128, 16, 32, 32)
    x = inception(x, 128, 128, 192, 32, 96, 64)
    x = n.pool(x, "max", 3, 2, ceil=True)
    for cfg in ((192, 96, 208, 16, 48, 64), (160, 112, 224, 24, 64, 64), (128, 128, 256, 24, 64, 64),
                (112, 144, 288, 32, 64, 64), (256, 160, 320, 32, 128, 128)):
        x = inception(x, *cfg)
    x = n.pool(x, "max", 3 if caffe else 2, 2, ceil=True)
    x = inception(x, 256, 160, 320, 32, 128, 128)
    x = inception(x, 384, 192, 384, 48, 128, 128)
    return n.classifier(x)


def inception_v3(n: Net) -> str:
    """torchvision Inception-v3 (no aux head at inference; AI Hub exports it at 224x224)."""
    def conv(x, c, k, s=1, p=None):  # torchvision pads every conv to keep its size but the 3x3 stride-2 ones
        return n.conv(x, c, k, s, 0 if p is None and k == 3 and s == 2 else p)

    def avg(x):
        return n.pool(x, "avg", 3, 1, 1)

    def block_a(x, pool):
        b5 = conv(conv(x, 48, 1), 64, 5)
        b3 = conv(conv(conv(x, 64, 1), 96, 3), 96, 3)
        return n.concat([conv(x, 64, 1), b5, b3, conv(avg(x), pool, 1)])

    def block_b(x):
        b3 = conv(conv(conv(x, 64, 1), 96, 3), 96, 3, 2)
        return n.concat([conv(x, 384, 3, 2), b3, n.pool(x, "max", 3, 2)])

    def block_c(x, c7):
        b7 = conv(conv(conv(x, c7, 1), c7, (1, 7)), 192, (7, 1))
        d = conv(x, c7, 1)
        for k, c in (((7, 1), c7), ((1, 7), c7), ((7, 1), c7), ((1, 7), 192)):
            d = conv(d, c, k)
        return n.concat([conv(x, 192, 1), b7, d, conv(avg(x), 192, 1)])

    def block_d(x):
        b3 = conv(conv(x, 192, 1), 320, 3, 2)
        b7 = conv(conv(conv(conv(x, 192, 1), 192, (1, 7)), 192, (7, 1)), 192, 3, 2)
        return n.concat([b3, b7, n.pool(x, "max", 3, 2)])

    def block_e(x):
        b3 = conv(x, 384, 1)
        d = conv(conv(x, 448, 1), 384, 3)
        return n.concat([conv(x, 320, 1), conv(b3, 384, (1, 3)), conv(b3, 384, (3, 1)),
                         conv(d, 384, (1, 3)), conv(d, 384, (3, 1)), conv(avg(x), 192, 1)])

    x = conv(conv(n.x0, 32, 3, 2), 32, 3, p=0)
    x = n.pool(conv(x, 64, 3), "max", 3, 2)
    x = n.pool(conv(conv(x, 80, 1), 192, 3, p=0), "max", 3, 2)
    for pool in (32, 64, 64):
        x = block_a(x, pool)
    x = block_b(x)
    for c7 in (128, 160, 160, 192):
        x = block_c(x, c7)
    x = block_e(block_e(block_d(x)))
    return n.classifier(x)


def densenet(n: Net, blocks, growth: int = 32, init: int = 64, bn_size: int = 4) -> str:
    """torchvision DenseNet. Each layer's BatchNorm acts on the concatenation before its ReLU,
    so it cannot fold into a convolution: it stays a BatchNormalization node; the BatchNorm
    between a layer's two convolutions folds into the first."""
    def norm_relu(x):
        c = n.shapes[x][0]
        y = n.op("BatchNormalization", [x, n.const((c,), count=True), n.const((c,), count=True),
                                        n.const((c,), value=np.zeros(c)), n.const((c,), value=np.ones(c))],
                 n.shapes[x], epsilon=1e-5)  # running mean 0, variance 1: a runnable graph
        return n.act(y, "relu")

    x = n.pool(n.conv(n.x0, init, 7, 2, 3, bias=True), "max", 3, 2, 1)
    for i, layers in enumerate(blocks):
        feats = [x]
        for _ in range(layers):
            y = n.conv(norm_relu(n.concat(feats) if len(feats) > 1 else feats[0]), bn_size * growth, 1, 1, 0)
            feats.append(n.conv(y, growth, 3, 1, 1, act=None, bias=False))
        x = n.concat(feats)
        if i < len(blocks) - 1:
            y = n.conv(norm_relu(x), n.shapes[x][0] // 2, 1, 1, 0, act=None, bias=False)
            x = n.pool(y, "avg", 2, 2)
    return n.classifier(norm_relu(x))


def shufflenet_v2(n: Net, stage_out) -> str:
    x = n.conv(n.x0, stage_out[0], 3, 2)
    x = n.pool(x, "max", 3, 2, 1)

    def shuffle(x):
        c, h, w = n.shapes[x]
        y = n.reshape(x, (2, c // 2, h, w))
        y = n.op("Transpose", [y], (c // 2, 2, h, w), perm=[0, 2, 1, 3, 4])
        return n.reshape(y, (c, h, w))

    for out, reps in zip(stage_out[1:4], (4, 8, 4)):
        bf = out // 2
        for i in range(reps):
            cin, (c, h, w) = n.shapes[x][0], n.shapes[x]
            if i == 0:
                b1 = n.conv(n.conv(x, cin, 3, 2, groups=cin, act=None), bf, 1, 1, 0)
                x2 = x
                s = 2
            else:
                split = n.op("Split", [x, n.const((2,), np.int64, value=[c // 2, c // 2])], None, axis=1)
                # Split has two outputs: rename the node's outputs explicitly
                node = n.nodes[-1]
                b1, x2 = f"{split}_a", f"{split}_b"
                del node.output[:]
                node.output.extend([b1, x2])
                n.shapes[b1] = n.shapes[x2] = (c // 2, h, w)
                s = 1
            y = n.conv(x2, bf, 1, 1, 0)
            y = n.conv(y, bf, 3, s, groups=bf, act=None)
            y = n.conv(y, bf, 1, 1, 0)
            x = shuffle(n.concat([b1, y]))
    x = n.conv(x, stage_out[4], 1, 1, 0)
    c = n.shapes[x][0]
    y = n.op("ReduceMean", [x], (c,), axes=[2, 3], keepdims=0)
    return n.linear(y, 1000)


def mnasnet(n: Net, alpha: float) -> str:
    def r8(v):  # torchvision _round_to_multiple_of(v, 8, 0.9)
        new = max(8, int(v + 4) // 8 * 8)
        return new if new >= 0.9 * v else new + 8

    d = [r8(c * alpha) for c in (32, 16, 24, 40, 80, 96, 192, 320)]
    x = n.conv(n.x0, d[0], 3, 2)
    x = n.conv(x, d[0], 3, 1, groups=d[0])
    x = n.conv(x, d[1], 1, 1, 0, act=None)
    for cin, cout, k, s, e, reps in ((d[1], d[2], 3, 2, 3, 3), (d[2], d[3], 5, 2, 3, 3), (d[3], d[4], 5, 2, 6, 3),
                                     (d[4], d[5], 3, 1, 6, 2), (d[5], d[6], 5, 2, 6, 4), (d[6], d[7], 3, 1, 6, 1)):
        for i in range(reps):
            stride, ci = (s if i == 0 else 1), n.shapes[x][0]
            y = n.conv(x, ci * e, 1, 1, 0)
            y = n.conv(y, ci * e, k, stride, groups=ci * e)
            y = n.conv(y, cout, 1, 1, 0, act=None)
            x = n.add(y, x) if stride == 1 and ci == cout else y
    x = n.conv(x, 1280, 1, 1, 0)
    c = n.shapes[x][0]
    y = n.op("ReduceMean", [x], (c,), axes=[2, 3], keepdims=0)
    return n.linear(y, 1000)


def regnet_widths(depth, w_0, w_a, w_m, group_width):
    """Stage widths, depths and group widths of torchvision's BlockParams.from_init_params."""
    widths_cont = np.arange(depth) * w_a + w_0
    caps = np.round(np.log(widths_cont / w_0) / math.log(w_m))
    bw = (np.round(np.divide(w_0 * np.power(w_m, caps), 8)) * 8).astype(int).tolist()
    splits = [w != wp or r != rp for w, wp, r, rp in zip(bw + [0], [0] + bw, bw + [0], [0] + bw)]
    stage_w = [w for w, t in zip(bw, splits[:-1]) if t]
    stage_d = np.diff([d for d, t in enumerate(splits) if t]).astype(int).tolist()
    gws = [min(group_width, w) for w in stage_w]
    stage_w = [make_divisible(w, g) for w, g in zip(stage_w, gws)]
    return stage_w, stage_d, gws


def regnet(n: Net, depth, w_0, w_a, w_m, group_width, se_ratio=None) -> str:
    widths, depths, gws = regnet_widths(depth, w_0, w_a, w_m, group_width)
    x = n.conv(n.x0, 32, 3, 2)
    for w, d, g in zip(widths, depths, gws):
        for i in range(d):
            s, cin = (2 if i == 0 else 1), n.shapes[x][0]
            short = n.conv(x, w, 1, s, 0, act=None) if (cin != w or s != 1) else x
            y = n.conv(x, w, 1, 1, 0)
            y = n.conv(y, w, 3, s, 1, groups=w // g)
            if se_ratio:
                y = n.se(y, round(se_ratio * cin), act="relu", gate="sigmoid")
            y = n.conv(y, w, 1, 1, 0, act=None)
            x = n.act(n.add(y, short), "relu")
    return n.classifier(x)


def alexnet(n: Net) -> str:
    """The BVLC (Caffe) AlexNet of the ncnn benchmark: grouped convs and LRNs, 227x227."""
    n.bn = False
    x = n.conv(n.x0, 96, 11, 4, 0)
    x = n.op("LRN", [x], n.shapes[x], size=5, alpha=1e-4, beta=0.75)
    x = n.pool(x, "max", 3, 2, ceil=True)
    x = n.conv(x, 256, 5, 1, 2, groups=2)
    x = n.op("LRN", [x], n.shapes[x], size=5, alpha=1e-4, beta=0.75)
    x = n.pool(x, "max", 3, 2, ceil=True)
    x = n.conv(x, 384, 3, 1, 1)
    x = n.conv(x, 384, 3, 1, 1, groups=2)
    x = n.conv(x, 256, 3, 1, 1, groups=2)
    x = n.flatten(n.pool(x, "max", 3, 2, ceil=True))
    x = n.linear(n.linear(x, 4096, act="relu"), 4096, act="relu")
    return n.linear(x, 1000)


def vgg16(n: Net) -> str:
    n.bn = False
    x = n.x0
    for c, reps in ((64, 2), (128, 2), (256, 3), (512, 3), (512, 3)):
        for _ in range(reps):
            x = n.conv(x, c, 3, 1, 1)
        x = n.pool(x, "max", 2, 2)
    x = n.flatten(x)
    x = n.linear(n.linear(x, 4096, act="relu"), 4096, act="relu")
    return n.linear(x, 1000)


def convnext(n: Net, depths, dims) -> str:
    """torchvision ConvNeXt: depthwise 7x7, channels-last LayerNorm, MLP x4 with GELU,
    layer scale; LayerNorm2d + 2x2 stride-2 conv between stages."""
    n.bn = False

    def ln2d(x):  # LayerNorm over channels of an NCHW tensor, as exported (permute, LN, permute)
        y = n.transpose(x, (0, 2, 3, 1))
        return n.transpose(n.layernorm(y), (0, 3, 1, 2))

    x = ln2d(n.conv(n.x0, dims[0], 4, 4, 0, act=None))
    for stage, (d, c) in enumerate(zip(depths, dims)):
        if stage > 0:
            x = n.conv(ln2d(x), c, 2, 2, 0, act=None)
        for _ in range(d):
            y = n.conv(x, c, 7, 1, 3, groups=c, act=None)
            y = n.layernorm(n.transpose(y, (0, 2, 3, 1)))
            y = n.linear(n.linear(y, 4 * c, act="gelu"), c)
            y = n.mul(y, n.const((c,), count=True))  # layer scale
            x = n.add(n.transpose(y, (0, 3, 1, 2)), x)
    x = n.gap(x)
    x = n.flatten(ln2d(x))
    return n.linear(x, 1000)


def vit(n: Net, patch=16, dim=768, layers=12, heads=12, mlp=3072) -> str:
    """torchvision VisionTransformer (ViT-B/16 defaults): class token, learned positions,
    pre-norm encoder layers with multi-head attention as exported (MatMuls + Softmax)."""
    n.bn = False
    x = n.conv(n.x0, dim, patch, patch, 0, act=None)
    _, h, w = n.shapes[x]
    tokens = h * w
    x = n.transpose(n.reshape(x, (dim, tokens)), (0, 2, 1))
    cls = n.const((1, 1, dim), count=True)
    x = n.op("Concat", [cls, x], (tokens + 1, dim), axis=1)
    t = tokens + 1
    x = n.add(x, n.const((1, t, dim), count=True))
    hd = dim // heads
    for _ in range(layers):
        y = n.layernorm(x)
        qkv = n.linear(y, 3 * dim)
        qkv = n.transpose(n.reshape(qkv, (t, 3, heads, hd)), (2, 0, 3, 1, 4))  # (3, 1, heads, t, hd)
        # three slices of the first axis
        q, k, v = (n.op("Gather", [qkv, n.const((), np.int64, value=i)], (heads, t, hd), axis=0) for i in range(3))
        n.shapes[q] = n.shapes[k] = n.shapes[v] = (heads, t, hd)
        kt = n.op("Transpose", [k], (heads, hd, t), perm=[0, 1, 3, 2])
        s = n.op("MatMul", [q, kt], (heads, t, t))
        s = n.op("Mul", [s, n.const((), value=1.0 / math.sqrt(hd))], (heads, t, t))
        a = n.op("Softmax", [s], (heads, t, t), axis=-1)
        o = n.op("MatMul", [a, v], (heads, t, hd))
        o = n.reshape(n.op("Transpose", [o], (t, heads, hd), perm=[0, 2, 1, 3]), (t, dim))
        x = n.add(x, n.linear(o, dim))
        y = n.linear(n.linear(n.layernorm(x), mlp, act="gelu"), dim)
        x = n.add(x, y)
    x = n.layernorm(x)
    x = n.op("Gather", [x, n.const((), np.int64, value=0)], (dim,), axis=1)
    return n.linear(x, 1000)


# (expansion, out channels, kernel, stride) per inverted-residual block of the MediaPipe hand
# landmark model (the "full" HandLandmarkDetector of the gesture recogniser); a block whose
# stride is 1 and whose width is kept adds its input
HAND_LANDMARK_BLOCKS = ((4, 24, 3, 2), (6, 24, 3, 1), (6, 40, 5, 2), (6, 40, 5, 1), (6, 80, 3, 2), (6, 80, 3, 1),
                        (6, 80, 3, 1), (6, 112, 5, 1), (6, 112, 5, 1), (6, 112, 5, 1), (6, 192, 5, 2),
                        (6, 192, 5, 1), (6, 192, 5, 1), (6, 192, 5, 1))


def same_pads(k: int, s: int) -> tuple[int, int, int, int]:
    """TensorFlow 'SAME' padding of an even-sized input (top, left, bottom, right): a
    stride-2 window puts the extra row and column after the input."""
    if s == 1:
        return (k // 2,) * 4
    lo, hi = (k - 2) // 2, k - 2 - (k - 2) // 2
    return lo, lo, hi, hi


def hand_landmarks(n: Net):
    """Outputs: 63 image-space coordinates, hand presence, handedness, 63 world coordinates.
    The exported graph pads explicitly before each convolution; deployment compilers fold a
    constant Pad into the convolution's pads, as here. No BatchNorm: every convolution has
    its own bias."""
    n.bn = False
    x = n.conv(n.x0, 24, 3, 2, p=same_pads(3, 2), act="relu6")
    x = n.conv(n.conv(x, 24, 3, p=1, groups=24, act="relu6"), 16, 1, act=None)
    for e, c, k, s in HAND_LANDMARK_BLOCKS:
        cin = n.shapes[x][0]
        y = n.conv(x, cin * e, 1, act="relu6")
        y = n.conv(y, cin * e, k, s, p=same_pads(k, s), groups=cin * e, act="relu6")
        y = n.conv(y, c, 1, act=None)
        x = n.add(y, x) if s == 1 and c == cin else y
    x = n.conv(n.conv(x, 1152, 1, act="relu6"), 1152, 3, p=1, groups=1152, act="relu6")
    f = n.op("ReduceMean", [x], (1152,), axes=[2, 3], keepdims=0)
    presence, handed = (n.act(n.linear(f, 1), "sigmoid") for _ in range(2))
    return n.linear(f, 63), presence, handed, n.linear(f, 63)


def gesture_mlp(n: Net, classes: int = 8, width: int = 128, blocks: int = 7):
    """MediaPipe's canned gesture classifier: one residual MLP (a dense layer, then `blocks`
    pre-activation residual dense layers, BatchNorm and SiLU before each) run on the hand's
    64 landmark features and on their mirror image, the two summed, embedded, scaled and
    classified. Both inputs share the MLP's weights."""
    mirrored = n.add_input("mirrored_hand", (1, 64))

    def mlp(x):
        z = n.linear(x, width)
        s = n.add(z, n.linear(n.act(n.batchnorm(z), "silu"), width))
        for _ in range(blocks - 1):
            s = n.add(s, n.linear(n.act(n.batchnorm(s), "silu"), width))
        return s

    a = mlp(n.x0)
    params = n.params
    b = mlp(mirrored)
    n.params = params  # the weights are shared: counted once (each branch still reads them)
    emb = n.linear(n.act(n.batchnorm(n.add(a, b)), "silu"), width)
    scaled = n.add(n.mul(emb, n.const((width,), count=True)), n.const((width,), count=True))
    logits = n.linear(n.act(scaled, "relu"), classes)
    return n.op("Softmax", [logits], (classes,), axis=-1)


def face_3dmm(n: Net):
    """Qualcomm AI Hub's FaceMap 3DMM: the image scaled by 255, a 1x1 convolution to one grey
    channel, then a ResNet-18 at half width (its last unit at full width, 512) on 128x128,
    regressing 265 face-model parameters. The exported graph pads before its stem's max
    pool; the compiler folds that into the pool's pads, as here."""
    x = n.mul(n.x0, n.const((), value=255.0))
    x = n.conv(x, 1, 1, act=None, bn=False)
    x = n.conv(x, 32, 7, 2, p=3)
    c, h, w = n.shapes[x]
    x = n.op("MaxPool", [x], (c, (h + 1 - 3) // 2 + 1, (w + 1 - 3) // 2 + 1), kernel_shape=[3, 3], strides=[2, 2],
             pads=[0, 0, 1, 1])
    for stage, widths in enumerate(((32, 32), (64, 64), (128, 128), (256, 512))):
        for unit, cout in enumerate(widths):
            s = 2 if unit == 0 and stage else 1
            identity = x if (n.shapes[x][0] == cout and s == 1) else n.conv(x, cout, 1, s, act=None)
            y = n.conv(n.conv(x, cout, 3, s), cout, 3, act=None)
            x = n.act(n.add(y, identity), "relu")
    x = n.op("AveragePool", [x], (n.shapes[x][0], 1, 1), kernel_shape=[4, 4], strides=[1, 1])
    return n.linear(n.flatten(x), 265)


# --- MediaPipe's BlazeBlock networks, as zmurez/MediaPipePyTorch defines them (the code Qualcomm
# AI Hub exports for mediapipe_hand, mediapipe_face and mediapipe_pose). The export pads the
# input and each stride-2 block's input explicitly; the compiler folds a constant Pad into
# the convolution after it, as here. No BatchNorm: every convolution has its own bias.
def blaze_block(n: Net, x, cout, k=3, s=1, act="relu", skip_proj=False) -> str:
    """Depthwise k x k (stride s) then 1x1 to cout, plus a shortcut (the input max-pooled
    where s = 2, widened by a 1x1 convolution (skip_proj) or by zero channels), then act."""
    cin = n.shapes[x][0]
    pads = (k // 2,) * 4 if s == 1 else ((0, 0, 2, 2) if k == 3 else (1, 1, 2, 2))
    y = n.conv(n.conv(x, cin, k, s, p=pads, groups=cin, act=None), cout, 1, act=None)
    short = n.pool(x, "max", 2, 2) if s == 2 else x
    if skip_proj:
        short = n.conv(short, cout, 1, act=None)
    elif cout > cin:
        c, h, w = n.shapes[short]
        short = n.op("Pad", [short, n.const((8,), np.int64, value=[0, 0, 0, 0, 0, cout - cin, 0, 0])], (cout, h, w))
    return n.act(n.add(y, short), act)


def blaze_stage(n: Net, x, widths, k=3, act="relu", skip_proj=False) -> str:
    """widths: (cout, stride) per block."""
    for cout, s in widths:
        x = blaze_block(n, x, cout, k, s, act, skip_proj=skip_proj and s == 2)
    return x


def blaze_stem(n: Net, cout, k=3, act="relu") -> str:
    """The stride-2 stem convolution on the input padded by one row and column after it."""
    return n.conv(n.x0, cout, k, 2, p=(0, 0, 1, 1), act=act)


def anchor_heads(n: Net, feats, coords: int):
    """SSD-style heads: per (feature map, anchors per cell) a 1x1 classifier and regressor,
    laid out cell-major (NHWC) and concatenated: (A, coords) boxes, (A, 1) scores."""
    boxes, scores = [], []
    for f, a in feats:
        for width, out in ((a, scores), (a * coords, boxes)):
            y = n.conv(f, width, 1, act=None)
            c, h, w = n.shapes[y]
            out.append(n.reshape(n.transpose(y, (0, 2, 3, 1)), (h * w * a, width // a)))
    return tuple(n.op("Concat", xs, (sum(n.shapes[x][0] for x in xs), n.shapes[xs[0]][1]), axis=1)
                 for xs in (boxes, scores))


def upsample2(n: Net, x) -> str:
    """Bilinear x2 (F.interpolate, as exported: Resize with constant scales)."""
    c, h, w = n.shapes[x]
    return n.op("Resize", [x, "", n.const((4,), value=[1, 1, 2, 2])], (c, 2 * h, 2 * w), mode="linear")


def up_transpose(n: Net, x, cout) -> str:
    """A 2x2 stride-2 transposed convolution to cout, then ReLU."""
    c, h, w = n.shapes[x]
    up = n.op("ConvTranspose", [x, n.const((c, cout, 2, 2), count=True), n.const((cout,), count=True)],
              (cout, 2 * h, 2 * w), kernel_shape=[2, 2], strides=[2, 2])
    return n.act(up, "relu")


def _repeat(c, count, first_stride=1):
    """blaze_stage widths: `count` blocks to c channels, the first with stride first_stride."""
    return [(c, first_stride)] + [(c, 1)] * (count - 1)


def blaze_palm(n: Net):
    """BlazePalm, 256x256: 2944 anchors of 18 coordinates (box, 7 keypoints)."""
    n.bn = False
    x = blaze_stem(n, 32)
    x = blaze_stage(n, x, _repeat(32, 7) + _repeat(64, 8, 2) + _repeat(128, 8, 2))
    y = blaze_stage(n, x, _repeat(256, 8, 2))
    z = blaze_stage(n, y, _repeat(256, 8, 2))
    y = blaze_block(n, n.add(y, up_transpose(n, z, 256)), 256)
    x = blaze_block(n, n.add(x, up_transpose(n, y, 128)), 128)
    return anchor_heads(n, ((x, 2), (y, 2), (z, 6)), 18)


def blaze_hand_landmarks(n: Net):
    """BlazeHandLandmark, 256x256 (mediapipe_hand's landmark model): an hourglass of 5x5
    BlazeBlocks, then 21 x 3 landmarks, hand flag and handedness from a 2x2 convolution."""
    n.bn = False
    x = blaze_stem(n, 24)
    x = blaze_stage(n, x, [(24, 1), (24, 1), (48, 2)], k=5)
    y = blaze_stage(n, x, [(48, 1), (48, 1), (96, 2)], k=5)
    z = blaze_stage(n, y, [(96, 1), (96, 1), (96, 2)], k=5)
    w = blaze_stage(n, z, [(96, 1), (96, 1), (96, 2)], k=5)
    z = blaze_block(n, n.add(z, upsample2(n, w)), 96, 5)
    y = n.conv(blaze_block(n, n.add(y, upsample2(n, z)), 96, 5), 48, 1, act=None)
    x = n.add(x, upsample2(n, y))
    x = blaze_stage(n, x, _repeat(48, 4) + _repeat(96, 5, 2) + _repeat(288, 5, 2) * 4, k=5)
    heads = [n.conv(x, c, 2, p=0, act=None) for c in (1, 1, 63)]
    flag, handed = (n.act(h, "sigmoid") for h in heads[:2])
    return flag, handed, n.op("Div", [heads[2], n.const((), value=256.0)], n.shapes[heads[2]])


def blaze_face_landmarks(n: Net):
    """BlazeFaceLandmark, 192x192 (mediapipe_face's landmark model, PReLU everywhere): 468 x 3
    face mesh points and a face flag."""
    n.bn = False
    x = blaze_stem(n, 16, act="prelu")
    x = blaze_stage(n, x, [(16, 1), (16, 1), (32, 2), (32, 1), (32, 1), (64, 2), (64, 1), (64, 1), (128, 2),
                           (128, 1), (128, 1), (128, 2), (128, 1), (128, 1)], act="prelu")
    outs = []
    for blocks, cout in ((_repeat(128, 3, 2), 1404), (_repeat(128, 1, 2), 1)):
        h = blaze_stage(n, x, blocks, act="prelu")
        h = blaze_block(n, n.conv(h, 32, 1, act="prelu"), 32, act="prelu")
        outs.append(n.conv(h, cout, 3, p=0, act=None))
    return n.act(outs[1], "sigmoid"), n.op("Div", [outs[0], n.const((), value=192.0)], n.shapes[outs[0]])


def blaze_pose_detector(n: Net):
    """BlazePose's detector, 128x128: a stride-1 5x5 stem, 5x5 BlazeBlocks with projected
    shortcuts, 896 anchors of 12 coordinates."""
    n.bn = False
    x = n.conv(n.x0, 48, 5, 1, act="relu")
    x = blaze_stage(n, x, _repeat(48, 4, 1)[1:] + _repeat(64, 4, 2) + _repeat(96, 7, 2) + _repeat(128, 8, 2),
                    k=5, skip_proj=True)
    h = blaze_stage(n, x, _repeat(256, 7, 2), k=5, skip_proj=True)
    return anchor_heads(n, ((x, 2), (h, 6)), 12)


def blaze_pose_landmarks(n: Net):
    """BlazePoseLandmark, 256x256: an encoder, a top-down path of depthwise-separable merges
    (the segmentation mask at 128x128) and a second encoder to 31 x 4 landmarks and a flag."""
    n.bn = False
    def sep(t, cout):  # depthwise 3x3, 1x1 to cout, ReLU
        return n.conv(n.conv(t, n.shapes[t][0], 3, groups=n.shapes[t][0], act=None), cout, 1, act="relu")

    x = blaze_stage(n, blaze_stem(n, 24), [(24, 1), (24, 1)])
    y = blaze_stage(n, x, _repeat(48, 4, 2))
    z = blaze_stage(n, y, _repeat(96, 5, 2))
    w = blaze_stage(n, z, _repeat(192, 6, 2))
    v = blaze_stage(n, w, _repeat(288, 7, 2))
    w1 = n.add(sep(w, 48), upsample2(n, sep(v, 48)))
    z1 = n.add(sep(z, 48), upsample2(n, w1))
    y1 = n.add(sep(y, 48), upsample2(n, z1))
    seg = n.add(sep(x, 8), upsample2(n, sep(y1, 8)))
    seg = n.conv(sep(seg, 8), 1, 3, act=None)
    out = n.add(blaze_stage(n, y1, _repeat(96, 5, 2)), sep(z, 96))
    out = n.add(blaze_stage(n, out, _repeat(192, 6, 2)), sep(w, 192))
    out = n.add(blaze_stage(n, out, _repeat(288, 7, 2)), sep(v, 288))
    out = blaze_stage(n, out, _repeat(288, 8, 2) + _repeat(288, 7, 2) + [(288, 1)])
    flag = n.act(n.conv(out, 1, 2, p=0, act=None), "sigmoid")
    marks = n.conv(out, 124, 2, p=0, act=None)
    return flag, n.op("Div", [marks, n.const((), value=256.0)], n.shapes[marks]), seg


def _spec(build, params, reference, **extra) -> dict:
    return {"build": build, "params": params, "reference": reference, **extra}


TV = "torchvision.models (pytorch/vision), the implementation Qualcomm AI Hub exports"
MODELS = {
    "resnet18": _spec(lambda n: resnet(n, (2, 2, 2, 2), False), params=11689512, reference=TV),
    "resnet50": _spec(lambda n: resnet(n, (3, 4, 6, 3), True), params=25557032, reference=TV),
    "resnet101": _spec(lambda n: resnet(n, (3, 4, 23, 3), True), params=44549160, reference=TV),
    "resnext50": _spec(lambda n: resnet(n, (3, 4, 6, 3), True, 32, 4), params=25028904,
                      reference=TV + ": resnext50_32x4d"),
    "resnext101": _spec(lambda n: resnet(n, (3, 4, 23, 3), True, 32, 8), params=88791336,
                       reference=TV + ": resnext101_32x8d"),
    "wideresnet50": _spec(lambda n: resnet(n, (3, 4, 6, 3), True, 1, 128), params=68883240,
                         reference=TV + ": wide_resnet50_2"),
    "mobilenet_v2": _spec(mobilenet_v2, params=3504872, reference=TV),
    "mobilenet_v3_large": _spec(lambda n: mobilenet_v3(n, MBV3_LARGE, 960, 1280), params=5483032, reference=TV),
    "mobilenet_v3_small": _spec(lambda n: mobilenet_v3(n, MBV3_SMALL, 576, 1024), params=2542856, reference=TV),
    "efficientnet_b0": _spec(lambda n: efficientnet(n, 1.0, 1.0), params=5288548, reference=TV),
    "efficientnet_b4": _spec(lambda n: efficientnet(n, 1.4, 1.8), params=19341616, reference=TV),
    "squeezenet1_1": _spec(squeezenet1_1, params=1235496, reference=TV),
    "googlenet": _spec(googlenet, params=6624904, reference=TV + " (aux heads off at inference)"),
    "shufflenet_v2": _spec(lambda n: shufflenet_v2(n, (24, 48, 96, 192, 1024)), params=1366792,
                          reference=TV + ": shufflenet_v2_x0_5"),
    "mnasnet05": _spec(lambda n: mnasnet(n, 0.5), params=2218512, reference=TV + ": mnasnet0_5"),
    "regnet": _spec(lambda n: regnet(n, 25, 88, 26.31, 2.25, 48), params=15296552,
                   reference=TV + ": regnet_x_3_2gf"),
    "regnet_y_800mf": _spec(lambda n: regnet(n, 14, 56, 38.84, 2.4, 16, 0.25), params=6432512, reference=TV),
    "convnext_tiny": _spec(lambda n: convnext(n, (3, 3, 9, 3), (96, 192, 384, 768)), params=28589128,
                          reference=TV),
    "vit": _spec(vit, params=86567656, reference=TV + ": vit_b_16"),
    "inception_v3": _spec(inception_v3, params=23834568, reference=TV + " (aux head off at inference)"),
    "densenet121": _spec(lambda n: densenet(n, (6, 12, 24, 16)), params=7978856, reference=TV),
    "efficientnet_v2_s": _spec(lambda n: efficientnet_v2(n, EFFNET_V2_S), params=21458488, reference=TV),
    "convnext_base": _spec(lambda n: convnext(n, (3, 3, 27, 3), (128, 256, 512, 1024)), params=88591464,
                          reference=TV),
    # MediaPipe's gesture recogniser as Qualcomm AI Hub exports it (qai_hub_models/models/
    # mediapipe_hand_gesture/model.py; parameter counts: its info.yaml, 2.72M and 143K)
    "mediapipe_hand_landmarks": _spec(hand_landmarks, params=2.72e6, normalize=False,
                                      reference="MediaPipe HandLandmarkDetector (gesture recogniser), 224x224"),
    # MediaPipe's BlazeBlock networks as Qualcomm AI Hub exports them (qai_hub_models/models/
    # mediapipe_{hand,hand_gesture,face,pose}/model.py, layers from zmurez/MediaPipePyTorch
    # blaze*.py; parameter counts: those modules' own, which their info.yaml rounds). The
    # gesture recogniser's PalmDetector is the same BlazePalm (same layer counts published).
    "mediapipe_palm_detector": _spec(blaze_palm, params=1763358, input=256, normalize=False,
                                     reference="BlazePalm (mediapipe_hand HandDetector), 256x256"),
    "mediapipe_hand_landmarks_256": _spec(blaze_hand_landmarks, params=2013857, input=256, normalize=False,
                                          reference="BlazeHandLandmark (mediapipe_hand HandLandmarkDetector), 256x256"),
    "mediapipe_face_landmarks": _spec(blaze_face_landmarks, params=604685, input=192, normalize=False,
                                      reference="BlazeFaceLandmark (mediapipe_face FaceLandmarkDetector), 192x192"),
    "mediapipe_pose_detector": _spec(blaze_pose_detector, params=818104, input=128, normalize=False,
                                     reference="BlazePose detector (mediapipe_pose PoseDetector), 128x128"),
    "mediapipe_pose_landmarks": _spec(blaze_pose_landmarks, params=3377310, input=256, normalize=False,
                                      reference="BlazePoseLandmark (mediapipe_pose PoseLandmarkDetector), 256x256"),
    "mediapipe_gesture_mlp": _spec(gesture_mlp, params=143752, shape=(1, 64), normalize=False,
                                   reference="MediaPipe CannedGestureClassifier: 2 x (1, 64) landmark features"),
    # qai_hub_models/models/facemap_3dmm (model.py, resnet_score_rgb.py; 5.42M parameters: its info.yaml)
    "facemap_3dmm": _spec(face_3dmm, params=5.42e6, input=128, normalize=False,
                          reference="FaceMap 3DMM: ResNet-18 at half width on a grey 128x128 face"),
    # the ncnn benchmark's networks (Tencent/ncnn benchmark/models/*.param layer lists)
    "ncnn_squeezenet": _spec(squeezenet1_1, params=1.235e6, input=227, normalize=False,
                            reference="SqueezeNet v1.1 (the ncnn benchmark's squeezenet), 227x227"),
    "ncnn_mobilenet": _spec(mobilenet_v1, params=4.23e6, normalize=False, reference="MobileNet v1 1.0"),
    "ncnn_mobilenet_v2": _spec(mobilenet_v2, params=3.50e6, normalize=False, reference="MobileNet v2 1.0"),
    "ncnn_shufflenet_v2": _spec(lambda n: shufflenet_v2(n, (24, 116, 232, 464, 1024)), params=2.28e6,
                               normalize=False, reference="ShuffleNet v2 1.0x"),
    "ncnn_mnasnet": _spec(lambda n: mnasnet(n, 1.0), params=4.38e6, normalize=False, reference="MnasNet-A1 1.0"),
    "ncnn_efficientnet_b0": _spec(lambda n: efficientnet(n, 1.0, 1.0), params=5.29e6, normalize=False,
                                 reference="EfficientNet-B0"),
    "ncnn_googlenet": _spec(lambda n: googlenet(n, caffe=True), params=6.99e6, normalize=False,
                           reference="BVLC GoogLeNet (5x5 branch, LRN)"),
    "ncnn_resnet18": _spec(lambda n: resnet(n, (2, 2, 2, 2), False, caffe=True), params=11.69e6 + 4160,
                          normalize=False, reference="Caffe ResNet-18 (projection on every stage's first block)"),
    "ncnn_resnet50": _spec(lambda n: resnet(n, (3, 4, 6, 3), True, caffe=True), params=25.56e6,
                          normalize=False, reference="Caffe ResNet-50 (stride on the first 1x1)"),
    "ncnn_alexnet": _spec(alexnet, params=60.97e6, input=227, normalize=False, reference="BVLC AlexNet"),
    "ncnn_vgg16": _spec(vgg16, params=138.36e6, normalize=False, reference="VGG-16"),
}


# Architecture families, for held-out evaluation that leaves a whole family out (`fit --cv`):
# a family shares its block design, so a model of it says much about its siblings. The zoo's
# models are ImageNet classifiers but for MediaPipe's: its gesture recogniser's hand models
# (landmarks, gestures), a family by task as well, and the BlazeBlock detectors and landmark
# models of hands, faces and poses.
FAMILIES = {
    "resnet": ("resnet18", "resnet50", "resnet101", "resnext50", "resnext101", "wideresnet50",
               "ncnn_resnet18", "ncnn_resnet50", "facemap_3dmm"),
    "mobilenet": ("mobilenet_v2", "mobilenet_v3_large", "mobilenet_v3_small", "ncnn_mobilenet", "ncnn_mobilenet_v2"),
    "efficientnet": ("efficientnet_b0", "efficientnet_b4", "efficientnet_v2_s", "ncnn_efficientnet_b0"),
    "mnasnet": ("mnasnet05", "ncnn_mnasnet"),
    "shufflenet": ("shufflenet_v2", "ncnn_shufflenet_v2"),
    "squeezenet": ("squeezenet1_1", "ncnn_squeezenet"),
    "inception": ("googlenet", "inception_v3", "ncnn_googlenet"),
    "regnet": ("regnet", "regnet_y_800mf"),
    "convnext": ("convnext_tiny", "convnext_base"),
    "vit": ("vit",),
    "densenet": ("densenet121",),
    "plain_cnn": ("ncnn_alexnet", "ncnn_vgg16"),
    "mediapipe_hands": ("mediapipe_hand_landmarks", "mediapipe_gesture_mlp"),
    "blazeblock": ("mediapipe_palm_detector", "mediapipe_hand_landmarks_256", "mediapipe_face_landmarks",
                   "mediapipe_pose_detector", "mediapipe_pose_landmarks"),
}
_FAMILY_OF = {m: f for f, models in FAMILIES.items() for m in models}


def family(name: str) -> str:
    """The architecture family of a zoo model; a model outside the zoo is its own family."""
    return _FAMILY_OF.get(name, name)


def build(name: str, weights: bool = False, input_size: int | None = None, seed: int = 0) -> onnx.ModelProto:
    """The model `name` of MODELS as an ONNX graph, batch 1: a 3 x input x input float image,
    or the input `shape` its spec gives."""
    if name not in MODELS:
        raise KeyError(f"no zoo model '{name}' (known: {', '.join(sorted(MODELS))})")
    spec = MODELS[name]
    size = input_size or spec.get("input", 224)
    n = Net(name, spec.get("shape", (1, 3, size, size)), weights=weights, seed=seed, normalize=spec.get("normalize", True))
    out = spec["build"](n)
    m = n.model(out)
    m.doc_string = f"{name}: {spec['reference']}; {n.params} parameters; random weights" if weights else \
        f"{name}: {spec['reference']}; {n.params} parameters; shape-only weights (costing)"
    m.metadata_props.add(key="parameters", value=str(n.params))
    return m


def parameters(model: onnx.ModelProto) -> int:
    for p in model.metadata_props:
        if p.key == "parameters":
            return int(p.value)
    return sum(int(math.prod(t.dims)) for t in model.graph.initializer)
