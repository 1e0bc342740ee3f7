"""sim.esim: the contrast-threshold event model, and the renderer feeding it."""

import cv2
import numpy as np
import pytest

from sim.esim import LIGHTING, EventSimulator, make_sensor, noise_events
from sim.render import SHIFT

W, H = 64, 48
QUIET = LIGHTING["normal"].quiet()


def _sensor(**kw):
    kw.setdefault("hot_fraction", 0.0)
    return make_sensor(W, H, 123, **kw)


def _edge_image(x_edge: float, bright_left: bool) -> np.ndarray:
    """A vertical edge at sub-pixel column x_edge, drawn the way the renderer draws
    (anti-aliased polygon at 1/16 px)."""
    img = np.full((H, W), 200 if not bright_left else 40, np.uint8)
    s = 1 << SHIFT
    poly = (np.array([[-2, -2], [x_edge, -2], [x_edge, H + 2], [-2, H + 2]]) * s).astype(np.int32)
    cv2.fillConvexPoly(img, poly, 200 if bright_left else 40, cv2.LINE_AA, SHIFT)
    return img


def _run(images, times, sensor=None, light=QUIET, seed=0, noise=False):
    sensor = sensor or _sensor()
    sim = EventSimulator(sensor, light, images[0], times[0], np.random.default_rng(seed))
    for t, img in zip(times[1:], images[1:]):
        sim.step(t, img)
    return sim.events(noise=noise)


def test_static_scene_without_noise_gives_no_events():
    rng = np.random.default_rng(0)
    img = cv2.GaussianBlur(rng.integers(0, 256, (H, W)).astype(np.uint8), (0, 0), 1.0)
    times = np.arange(0, 200_000, 500)
    ev = _run([img] * len(times), times)
    assert len(ev) == 0


def test_static_rendered_scene_gives_no_events():
    """The full renderer (background, hands, AA) on a frozen scene, noise off."""
    from sim.background import pixel_rays, render_background
    from sim.render import draw_view, view_geometry
    from sim.sequence import Scene, SequenceSpec, SimSettings
    from sim.motion import draw_style, head_motion, program_for
    from sim.background import make_background
    from sim.hand import participant
    from sim.rig import rig_for_resolution

    st = SimSettings(resolution=(96, 64), duration_s=0.5)
    rig = rig_for_resolution(96, 64)
    rng = np.random.default_rng(5)
    who = participant(4)
    spec = SequenceSpec(4, 32, 0, "normal", (0,))
    scene = Scene(spec, st, rig, draw_style(rng, program_for(32), who, 0.5),
                  head_motion(rng, 0.5), make_background(rng, rig))
    t = np.full(40, 250_000)  # the same instant 40 times
    parts, _, R_h, c_h = scene.at(t)
    vg = view_geometry(parts, rig.cam0, who.skin, who.sleeve)
    G, origin = scene.view_rays(R_h, c_h)[0]
    rays = pixel_rays(rig)[0]
    images = [draw_view(render_background(scene.background, rays, G[s], origin[s], (64, 96)),
                        vg, s) for s in range(len(t))]
    sensor = make_sensor(96, 64, 1, hot_fraction=0.0)
    sim = EventSimulator(sensor, QUIET, images[0], 0, np.random.default_rng(0))
    for k, img in enumerate(images[1:], 1):
        sim.step(1000 * k, img)
    assert len(sim.events(noise=False)) == 0


@pytest.mark.parametrize("bright_left, polarity", [(True, 1), (False, 0)])
def test_moving_edge_fires_right_polarity_along_its_path(bright_left, polarity):
    """An edge sweeping right at 100 px/s (0.05 px per 500 us step): the side that grows
    sets the polarity, and each event fires where the edge is at that time."""
    x0, speed = 10.0, 100e-6  # px, px per us
    times = np.arange(0, 400_001, 500)
    images = [_edge_image(x0 + speed * t, bright_left) for t in times]
    ev = _run(images, times)
    assert len(ev) > 30 * H
    assert np.all(ev.p == polarity)
    # Each pixel fires while the edge crosses it: the anti-aliased transition spans about
    # a pixel and a half, ending when the edge reaches the pixel's centre.
    lag = ev.x - (x0 + speed * ev.t)
    assert lag.min() > -0.25 and lag.max() < 1.75
    assert 0.2 < np.median(lag) < 1.0
    # Along the path: the mean event time of each column increases with the column.
    cols_fired = np.unique(ev.x)
    mean_t = [ev.t[ev.x == c].mean() for c in cols_fired]
    assert np.all(np.diff(mean_t) > 0)
    # Every column the edge passed fires, in every row, and none ahead of the edge.
    cols = np.arange(int(x0) + 2, int(x0 + speed * times[-1]) - 1)
    fired = np.zeros((H, W), bool)
    fired[ev.y, ev.x] = True
    assert fired[:, cols].all()
    assert not fired[:, int(x0 + speed * times[-1]) + 2:].any()


def test_timestamps_are_interpolated_between_steps():
    """One step ramps log intensity by 3.6 thresholds: 3 events per pixel at the times
    the linear ramp crosses each level, all inside the step."""
    sensor = make_sensor(W, H, 9, c_sigma=0.0, hot_fraction=0.0)
    C = float(sensor.c_on[0, 0])
    light = QUIET
    lut = light.log_lut()
    v0 = 60
    # Brightness so that log rises by ~3.6 C over the step.
    target = np.exp(lut[v0] + 3.6 * C)
    v1 = int(np.argmin(np.abs(np.exp(lut) - target)))
    a, b = np.full((H, W), v0, np.uint8), np.full((H, W), v1, np.uint8)
    sim = EventSimulator(sensor, light, a, 0, np.random.default_rng(1))
    ref0 = sim.ref.copy()
    sim.step(10_000, b)
    ev = sim.events(noise=False)
    dl = lut[v1] - lut[v0]
    n = np.floor((lut[v1] - ref0) / C).astype(int)
    assert len(ev) == n.sum() and np.all(ev.p == 1)
    assert ev.t.min() >= 0 and ev.t.max() <= 10_000
    # The k-th event of pixel 0 at the crossing of ref + k C.
    first = ev.y.astype(int) * W + ev.x == 0
    k = np.arange(1, first.sum() + 1)
    expect = (ref0[0] + k * C - lut[v0]) / dl * 10_000
    assert np.allclose(ev.t[first], np.floor(expect), atol=1)


def test_refractory_period_is_respected():
    sensor = _sensor(refractory_us=300, c_mean=0.05, c_sigma=0.005)
    times = np.arange(0, 50_001, 1000)
    rng = np.random.default_rng(3)
    images = [rng.integers(20, 235, (H, W)).astype(np.uint8) for _ in times]
    ev = _run(images, times, sensor)
    pix = ev.y.astype(np.int64) * W + ev.x
    order = np.lexsort((ev.t, pix))
    same = np.diff(pix[order]) == 0
    gaps = np.diff(ev.t[order])[same]
    assert len(ev) > 1000 and gaps.min() >= 300


def test_threshold_spread_and_hot_pixels():
    s = make_sensor(320, 180, 0, c_mean=0.3, c_sigma=0.035, hot_fraction=2e-4)
    assert abs(float(s.c_on.mean()) - 0.3) < 0.005
    assert 0.03 < float(s.c_on.std()) < 0.04
    assert len(s.hot_idx) == round(2e-4 * 320 * 180)
    light = LIGHTING["normal"]
    t, pix, p = noise_events(s, light, 0, 2_000_000, np.random.default_rng(0))
    assert np.all(np.diff(t) >= 0) and set(np.unique(p)) <= {0, 1}
    counts = np.bincount(pix, minlength=320 * 180)
    busiest = np.argsort(counts)[-len(s.hot_idx):]
    assert set(busiest.tolist()) == set(s.hot_idx.tolist())
    background = counts.sum() - counts[s.hot_idx].sum()
    expected = light.noise_hz * 320 * 180 * 2.0
    assert abs(background - expected) < 5 * np.sqrt(expected)


def test_low_light_has_lower_contrast_and_more_noise():
    normal, low = LIGHTING["normal"], LIGHTING["low"]
    ln, ll = normal.log_lut(), low.log_lut()
    assert ll[200] - ll[60] < ln[200] - ln[60]
    assert low.noise_hz > normal.noise_hz
