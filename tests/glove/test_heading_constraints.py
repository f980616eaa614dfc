"""Relative headings from the hinge constraints (glove.solver.heading_constraints): accuracy, causality, hands.

The kinematic tests build exact segment orientations from the hand model (a moving, tilting palm and
flexing digits), turn some IMUs' headings by a known offset, and check that the corrected joint angles come
back to the truth; the pipeline tests run the simulator with a steel table and a phone beside the hand.
"""

import dataclasses

import numpy as np
import pytest

from glove import quaternion as quat
from glove.calibration.session import calibrate_session
from glove.hand_model.hand import hand_from_size
from glove.hand_model.joints import JOINT_INDEX, SEGMENT_INDEX
from glove.hand_model.kinematics import forward
from glove.hardware.layouts import layout_segments
from glove.pipeline import Pipeline, PipelineSettings, reconstruct
from glove.simulator.scenario import Scenario, run_scenario
from glove.solver import FullLayoutSolver
from glove.solver.heading_constraints import (
    HINGE,
    TWO_DOF,
    HeadingConstraints,
    HeadingConstraintSettings,
    _rz,
    joint_constraints,
    minimise_two_dof,
)
from tests.glove.pipeline_feeding import batch_and_live

RATE = 100.0
HINGES = ("thumb_mcp_flex", "thumb_ip_flex", "index_pip_flex", "middle_pip_flex", "ring_pip_flex",
          "little_pip_flex")


def _rx(t):
    c, s = np.cos(t), np.sin(t)
    r = np.zeros(np.shape(t) + (3, 3))
    r[..., 0, 0], r[..., 1, 1], r[..., 1, 2], r[..., 2, 1], r[..., 2, 2] = 1.0, c, -s, s, c
    return r


def _motion(n=3000, seed=0):
    """Joint angles (n, 20) sweeping each digit's flexion, and earth <- palm (n, 3, 3) rolling and turning."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / RATE
    angles = np.zeros((n, 20))
    for j in range(20):
        f, ph = rng.uniform(0.1, 0.4), rng.uniform(0, 2 * np.pi)
        amp = 0.6
        angles[:, j] = 0.5 * amp + 0.5 * amp * np.sin(2 * np.pi * f * t + ph)
    for name in JOINT_INDEX:
        if name.endswith("_abd"):
            angles[:, JOINT_INDEX[name]] *= 0.2
    palm = _rz(0.8 * np.sin(2 * np.pi * 0.05 * t)) @ _rx(0.7 * np.sin(2 * np.pi * 0.13 * t))
    return angles, palm


def _world(hand, angles, palm, segs):
    rel = forward(hand.with_side("right"), angles).segment_rotation[:, [SEGMENT_INDEX[s] for s in segs]]
    return palm[:, None] @ rel


def _relative(palm, world):
    return np.swapaxes(palm, -1, -2)[:, None] @ world


@pytest.fixture(scope="module")
def kinematic():
    hand = hand_from_size(180.0)
    segs = layout_segments("full")
    angles, palm = _motion()
    world = _world(hand, angles, palm, segs)
    # Heading errors: a constant 20 deg on the index middle phalanx (a magnet near it), a drift of
    # 0.2 deg/s on the thumb's distal bone (6-axis, a gyroscope bias left over), and 15 deg on the proximal one.
    t = np.arange(angles.shape[0]) / RATE
    offsets = np.zeros((angles.shape[0], len(segs)))
    offsets[:, segs.index("index_middle")] = np.radians(20.0)
    offsets[:, segs.index("thumb_distal")] = np.radians(0.2) * t
    offsets[:, segs.index("thumb_proximal")] = np.radians(15.0)
    disturbed = _rz(offsets) @ world
    return hand, segs, angles, palm, disturbed


def _hinge_errors_deg(hand, segs, angles, palm, world, constraints=None):
    rel = _relative(palm, world)
    if constraints is not None:
        rel = constraints.correct(palm, rel)
    est = FullLayoutSolver(hand, segs, clip=False).solve(rel)
    cols = [JOINT_INDEX[n] for n in HINGES]
    return np.degrees(np.abs(est[:, cols] - angles[:, cols]))


def test_constraints_of_the_layouts():
    hand = hand_from_size(180.0)
    full = joint_constraints(hand, layout_segments("full"), two_dof=True)
    assert sorted(c.name for c in full if c.kind == HINGE) == sorted(
        ["thumb_mcp", "thumb_ip", "index_pip", "middle_pip", "ring_pip", "little_pip"])
    assert len([c for c in full if c.kind == TWO_DOF]) == 5
    # The reduced layout has no two neighbouring segments on a digit: only its 2-DoF roots.
    reduced = joint_constraints(hand, layout_segments("reduced"), two_dof=True)
    assert {c.name for c in reduced} == {"thumb_tmc", "ring_mcp"}
    for c in full:  # parents come first along each digit
        parents = [d.child for d in full[: full.index(c)]]
        assert c.parent == 0 or c.parent in parents


def test_injected_heading_offsets_are_removed_from_the_hinge_angles(kinematic):
    hand, segs, angles, palm, disturbed = kinematic
    before = _hinge_errors_deg(hand, segs, angles, palm, disturbed)
    hc = HeadingConstraints(hand, segs, RATE, HeadingConstraintSettings(window_s=5.0, thumb=True))
    after = _hinge_errors_deg(hand, segs, angles, palm, disturbed, hc)
    settled = slice(1500, None)  # 15 s: three time constants of the average
    assert np.sqrt(np.mean(before[settled] ** 2)) > 5.0  # the offsets do bend the hinges
    # Exact hinges and no noise: what is left is the average's lag behind the drifting thumb (window_s times
    # the drift: 1 deg) and the prior's pull (a few per cent of the offset where the axis is steep);
    # within 1.5 deg RMS on every hinge, 0.6 deg on the index PIP, whose axis stays nearly horizontal.
    rms = np.sqrt(np.mean(after[settled] ** 2, axis=0))
    assert rms.max() < 1.5, dict(zip(HINGES, rms.round(2)))
    assert rms[HINGES.index("index_pip_flex")] < 0.6
    # The offset of the index PIP is found (the correction undoes the injected turn) to within 1.5 deg: the
    # prior pulls it towards 0 by about prior_weight / (|a_h| |b_h| + prior_weight) of itself.
    k = [c.name for c in hc.constraints].index("index_pip")
    assert abs(np.degrees(hc.offsets_rad[k]) + 20.0) < 1.5


def test_undisturbed_orientations_are_left_as_they_are(kinematic):
    hand, segs, angles, palm, _ = kinematic
    world = _world(hand, angles, palm, segs)
    hc = HeadingConstraints(hand, segs, RATE, HeadingConstraintSettings(thumb=True))
    err = _hinge_errors_deg(hand, segs, angles, palm, world, hc)
    assert err.max() < 0.05


def test_chunks_of_any_size_give_the_batch_numbers(kinematic):
    hand, segs, _, palm, disturbed = kinematic
    n = 700
    palm, rel = palm[:n], _relative(palm[:n], disturbed[:n])
    settings = HeadingConstraintSettings(two_dof=True, thumb=True)
    batch = HeadingConstraints(hand, segs, RATE, settings).correct(palm[:n], rel)
    live_hc = HeadingConstraints(hand, segs, RATE, settings)
    rng = np.random.default_rng(1)
    parts, k = [], 0
    while k < n:
        m = int(rng.integers(1, 30))
        parts.append(live_hc.correct(palm[k:k + m], rel[k:k + m]))
        k += m
    np.testing.assert_allclose(np.concatenate(parts), batch, atol=1e-9)


def test_two_dof_minimiser_finds_the_least_squares_offset():
    rng = np.random.default_rng(3)
    delta0 = 0.4
    # Frames of the exact constraint a . Rz(delta0) b = 0 with the parent's axis tilted.
    rows = []
    for _ in range(200):
        a = rng.normal(size=3)
        a /= np.linalg.norm(a)
        v = np.cross(a, rng.normal(size=3))
        b = _rz(-delta0) @ (v / np.linalg.norm(v))
        z = (a[0] + 1j * a[1]) * (b[0] - 1j * b[1])
        rows.append([z.real, z.imag, a[2] * b[2]])
    w = np.array(rows)
    m = (w.T @ w / len(w))[None]
    assert abs(minimise_two_dof(m, 0.0)[0] - delta0) < 1e-6


@pytest.fixture(scope="module", params=["right", "left"])
def steel_sessions(request):
    side = request.param
    cal = calibrate_session(run_scenario(Scenario(motion="calibration", layout="full", seed=5, hand=side))).calibration
    rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=3, seed=5, hand=side, steel_table=True,
                                phone_cm=10.0))
    return side, cal, rec


def test_hinges_under_a_steel_table_and_a_phone(steel_sessions):
    side, cal, rec = steel_sessions
    hand = hand_from_size(180.0, side=side)
    segs = rec.glove.sensor_segments
    scored = rec.truth.phase_labels != "reference"
    pips = HINGES[2:]  # the default constrains the finger PIPs (the thumb's hinges are off: see the settings)
    cols = [JOINT_INDEX[n] for n in pips]

    def rmse(settings):
        out = reconstruct(rec, hand, cal, settings, solver=FullLayoutSolver(hand, segs))
        d = out.angles_rad[scored][:, cols] - rec.truth.angles_rad[scored][:, cols]
        return np.degrees(np.sqrt(np.mean(d * d, axis=0)))

    # The headings as the filter bends them: without the magnetometer screen, which now catches these sources
    # upstream (with it the PIPs are as good with the hinges as without, 1.43 deg mean on the left hand).
    unscreened = PipelineSettings(mag_screen=None, model_headings=False)
    off = rmse(unscreened)
    on = rmse(dataclasses.replace(unscreened, heading_constraints=HeadingConstraintSettings()))
    assert on.max() < 3.0, (dict(zip(pips, off.round(2))), dict(zip(pips, on.round(2))))
    assert on.mean() < off.mean()
    screened = rmse(PipelineSettings(heading_constraints=HeadingConstraintSettings()))
    assert screened.max() < 3.0


def test_pipeline_with_constraints_live_equals_batch(steel_sessions):
    side, cal, rec = steel_sessions
    hand = hand_from_size(180.0, side=side)
    settings = PipelineSettings(heading_constraints=HeadingConstraintSettings())
    n = 900  # through the reference pose, its release and the palm-yaw refinement
    batch, live = batch_and_live(
        lambda: Pipeline(rec.glove, hand, cal, settings, FullLayoutSolver(hand, rec.glove.sensor_segments)), rec, n)
    assert live.refined[-1]
    np.testing.assert_allclose(live.angles_rad, batch.angles_rad, atol=1e-9)
    np.testing.assert_allclose(live.segment_rot_palm, batch.segment_rot_palm, atol=1e-9)


class _TurnedPipeline(Pipeline):
    """The pipeline with one IMU's orientation turned about the vertical by ``turn_deg`` from ``TURN_FROM`` on
    (a heading error the filter did not see, e.g. a field bent at that IMU alone)."""

    imu = 0
    turn_deg = 0.0
    frames_seen = 0

    def _orient(self, gyr, acc, mag):
        q, status = super()._orient(gyr, acc, mag)
        k = np.arange(self.frames_seen, self.frames_seen + q.shape[0])
        self.frames_seen += q.shape[0]
        turn = np.where(k >= TURN_FROM, np.radians(self.turn_deg), 0.0)
        q = q.copy()
        q[:, self.imu] = quat.multiply(quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), turn), q[:, self.imu])
        return q, status


TURN_DEG, TURN_FROM = 25.0, 400


def test_a_heading_offset_injected_into_one_imu_of_a_simulated_session(steel_sessions):
    side, cal, _ = steel_sessions
    rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=3, seed=6, hand=side))
    hand = hand_from_size(180.0, side=side)
    segs = rec.glove.sensor_segments
    prox, mid = segs.index("index_proximal"), segs.index("index_middle")
    truth = forward(hand.with_side("right"), rec.truth.angles_rad).segment_rotation  # canonical, as the pipeline
    truth_rel = np.swapaxes(truth[:, SEGMENT_INDEX["index_proximal"]], -1, -2) @ truth[:, SEGMENT_INDEX["index_middle"]]

    def pip_error_deg(settings, turn_deg=TURN_DEG):
        """Median angle (deg) between the estimated and the true rotation proximal <- middle phalanx, from 5 s
        after the turn on (the average has taken it in)."""
        p = _TurnedPipeline(rec.glove, hand, cal, settings, FullLayoutSolver(hand, segs))
        p.imu, p.turn_deg = mid, turn_deg
        out = p.feed(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status, rec.device_timestamp_us)
        keep = out.frame_index >= TURN_FROM + 500
        r = out.segment_rot_palm[keep]
        est = np.swapaxes(r[:, prox], -1, -2) @ r[:, mid]
        return float(np.median(np.degrees(quat.angle_between(quat.from_matrix(est),
                                                             quat.from_matrix(truth_rel[out.frame_index[keep]])))))

    base = pip_error_deg(PipelineSettings(), 0.0)
    off = pip_error_deg(PipelineSettings())
    on = pip_error_deg(PipelineSettings(heading_constraints=HeadingConstraintSettings()))
    assert off > base + 15.0, (base, off, on)  # the 25 deg turn shows in the joint
    # Corrected to within 3 deg of what the undisturbed session gives: the prior keeps about
    # prior_weight / (|a_h| |b_h| + prior_weight), some 10 %, of the offset (measured 1-2.5 deg of the 25).
    assert on < base + 3.0, (base, off, on)
