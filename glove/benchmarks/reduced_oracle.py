"""What limits the reduced layout's accuracy? Oracles that see what its IMUs see, exactly (``glove-rehab bench
reduced-oracle``).

``bench reconstruction`` scores the reduced layout (6 IMUs) at a median per-joint RMSE of about 12 deg on
the held-out CyberGlove subjects, against a target of 8. The IMUs show a digit's abduction and, along it, the
sums of the flexions between consecutive IMUs (one IMU on the middle phalanx shows MCP + PIP, not how they
split); every other joint is a guess from the prior. This benchmark asks how good that guess can be at all:
each oracle is given those sums **exactly** (no IMU error, no calibration, no alignment, no solver; the
Gaussian ones allow 1 deg, :data:`ORACLE_NOISE_DEG`) for every
frame of the held-out subjects' reach-and-grasp trajectories (clipped to the published joint limits, as the
simulator plays them: ``docs/cyberglove-mapping.md``), and predicts all 20 joints:

- *prior mean*: the grasp prior's mean posture, no data;
- *Gaussian, shipped prior*: the conditional mean under the shipped grasp prior (its Gaussian, fitted on the
  training subjects), the best any estimator built on that prior can do on average;
- *nearest postures*: the mean of the ``k`` training postures (training subjects' posture database and
  trajectories) whose sums are nearest: a prior that is not Gaussian;
- *Gaussian, all five subjects*: the conditional mean under a Gaussian fitted on every subject, the held-out
  ones included (not a held-out figure: how far more subjects could take a Gaussian prior);
- *Gaussian, the held-out trajectories themselves*: a Gaussian fitted on the very motion scored (a prior
  that knew this hand's own synergies);
- *the shipped solver from exact orientations*: ``solver_for_layout`` of the layout given each IMU segment's true
  rotation relative to the palm (a 180 mm hand): what the solver and its prior give with no IMU error,
  calibration or alignment, beside ``bench reconstruction``'s whole pipeline.

Printed: per-joint RMSE (deg) and the median and worst over the 16 non-DIP joints, as ``bench reconstruction``
reports them. The DIP columns of the data are the CyberGlove software's function of PIP and are left out.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from glove.cli.options import bounded_int
from glove.hand_model.joints import JOINT_NAMES, N_JOINTS

_DIP = [j for j, n in enumerate(JOINT_NAMES) if n.endswith("_dip_flex")]
_MEASURED = [j for j in range(N_JOINTS) if j not in _DIP]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--motion-data", required=True, help="folder of the CyberGlove trials and posture databases")
    p.add_argument("--neighbours", type=bounded_int(1, 5000), default=100,
                   help="training postures the nearest-postures oracle averages (default 100)")
    p.add_argument("--layout", default="reduced", help="IMU layout whose view the oracles get (default reduced)")
    p.add_argument("--add-segments", default="",
                   help="comma-separated segments given one more IMU each (e.g. index_proximal): what would it gain?")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def observation_matrix(sensor_segments) -> np.ndarray:
    """``(M, 20)`` rows: the linear functions of the joint angles the IMUs of ``sensor_segments`` show, to first
    order: each digit's abduction (any IMU on it) and, along it, the sum of the flexions between consecutive
    IMUs (the first from the palm's), as :func:`glove.solver.mixture.undetermined_joints` reads them."""
    from glove.hand_model.hand import hand_from_size
    from glove.solver.geometry import digit_geometry, segment_position

    geometry = digit_geometry(hand_from_size(180.0))  # which joints a segment follows: the same for every size
    depth: dict[str, set[int]] = {}
    for seg in sensor_segments:
        if seg != "palm":
            digit, k = segment_position(seg)
            depth.setdefault(digit, set()).add(k)
    rows = []
    for digit, ks in depth.items():
        g = geometry[digit]
        row = np.zeros(N_JOINTS)
        row[g.abd] = 1.0
        rows.append(row)
        prev = 0
        for k in sorted(ks):
            row = np.zeros(N_JOINTS)
            row[list(g.flex[prev:k])] = 1.0
            rows.append(row)
            prev = k
    return np.array(rows)


ORACLE_NOISE_DEG = 1.0
"""RMS error (deg) the Gaussian oracles allow on what the IMUs show: near exact, but not zero, because the
CyberGlove covariance is nearly singular among the shown sums (its smallest directions are sensor artefacts,
and a posture clipped to the joint limits leaves them), so an exact conditional would amplify them."""


def gaussian_oracle(mean: np.ndarray, cov: np.ndarray, a: np.ndarray, truth: np.ndarray,
                    noise_deg: float = ORACLE_NOISE_DEG) -> np.ndarray:
    """Conditional mean ``(N, 20)`` of the joints under the Gaussian ``(mean, cov)`` given ``a @ theta`` with
    an error of ``noise_deg`` RMS (deg), for each posture of ``truth`` (N, 20) rad."""
    shown = a @ cov @ a.T + np.radians(noise_deg) ** 2 * np.eye(a.shape[0])
    gain = cov @ a.T @ np.linalg.inv(shown)
    return mean + ((truth - mean) @ a.T) @ gain.T


def nearest_oracle(train: np.ndarray, a: np.ndarray, truth: np.ndarray, k: int) -> np.ndarray:
    """Mean ``(N, 20)`` of the ``k`` postures of ``train`` (M, 20) whose ``a @ theta`` lie nearest to those of
    each posture of ``truth``."""
    from scipy.spatial import cKDTree

    _, idx = cKDTree(train @ a.T).query(truth @ a.T, k=min(k, train.shape[0]))
    idx = np.asarray(idx).reshape(truth.shape[0], -1)
    return train[idx].mean(axis=1)


def exact_orientation_solve(sensor_segments, truth: np.ndarray) -> np.ndarray:
    """The shipped solver's angles ``(N, 20)`` for postures ``truth`` (N, 20) rad seen through exact IMU
    orientations (each segment's true rotation relative to the palm) on a 180 mm hand."""
    from glove.hand_model.hand import hand_from_size
    from glove.hand_model.joints import SEGMENT_INDEX
    from glove.hand_model.kinematics import forward
    from glove.solver import solver_for_layout

    hand = hand_from_size(180.0)
    segments = tuple(sensor_segments)
    rot = forward(hand, truth).segment_rotation[:, [SEGMENT_INDEX[s] for s in segments]]
    return solver_for_layout(hand, segments).solve(rot)


def _score(est: np.ndarray, truth: np.ndarray) -> dict:
    rmse = np.degrees(np.sqrt(np.mean((est - truth) ** 2, axis=0)))
    worst = _MEASURED[int(np.argmax(rmse[_MEASURED]))]
    per_joint = {JOINT_NAMES[j]: round(float(rmse[j]), 2) for j in _MEASURED}
    return {"median_deg": round(float(np.median(rmse[_MEASURED])), 2), "worst_deg": round(float(rmse[worst]), 2),
            "worst_joint": JOINT_NAMES[worst], "rmse_deg": per_joint}


def run(args: argparse.Namespace) -> int:
    from glove.hand_model.hand import joint_limits_rad
    from glove.hand_model.joints import SEGMENT_INDEX
    from glove.hardware.layouts import layout_segments
    from glove.synergy.data import load_motion_data
    from glove.synergy.fit import fit_synergy_arrays
    from glove.synergy.model import load_synergy_model

    t0 = time.perf_counter()
    extra = tuple(x for x in args.add_segments.split(",") if x)
    unknown = [x for x in extra if x not in SEGMENT_INDEX or x == "palm"]
    if unknown:
        print(f"bench reduced-oracle: unknown segments {', '.join(unknown)}")
        return 2
    model = load_synergy_model()
    trained = [int(s[1:]) for s in model.provenance["training_subjects"]]
    held = [int(s[1:]) for s in model.provenance["held_out_subjects"]]
    try:
        test = load_motion_data(args.motion_data, held, postures=False)
        train = load_motion_data(args.motion_data, trained)
    except (FileNotFoundError, ValueError) as e:
        print(f"bench reduced-oracle: {e}")
        return 2
    lim = joint_limits_rad()
    truth = np.clip(np.concatenate(test.trajectories), lim[:, 0], lim[:, 1])  # as the simulator plays them
    segments = tuple(layout_segments(args.layout)) + tuple(x for x in extra if x not in layout_segments(args.layout))
    a = observation_matrix(segments)
    everyone = load_motion_data(args.motion_data, sorted(set(trained) | set(held)))
    all_model = fit_synergy_arrays(np.concatenate([everyone.postures, *everyone.trajectories]))
    own = fit_synergy_arrays(truth)
    train_postures = np.concatenate([train.postures, *train.trajectories])
    oracles = {
        "prior mean (no data)": np.broadcast_to(model.mean_rad, truth.shape),
        "Gaussian, shipped prior": gaussian_oracle(model.mean_rad, model.covariance(N_JOINTS), a, truth),
        f"nearest {args.neighbours} training postures": nearest_oracle(train_postures, a, truth, args.neighbours),
        "Gaussian, all five subjects (held-out ones too)": gaussian_oracle(
            all_model.mean_rad, all_model.covariance(N_JOINTS), a, truth),
        "Gaussian, the held-out trajectories themselves": gaussian_oracle(
            own.mean_rad, own.covariance(N_JOINTS), a, truth),
        "the shipped solver from exact orientations": exact_orientation_solve(segments, truth),
    }
    result = {"layout": args.layout, "added_segments": list(extra),
              "held_out_subjects": model.provenance["held_out_subjects"],
              "training_subjects": model.provenance["training_subjects"], "frames": int(truth.shape[0]),
              "observed": [" + ".join(JOINT_NAMES[j] for j in np.flatnonzero(r)) for r in a],
              "oracles": {name: _score(est, truth) for name, est in oracles.items()}}
    result["elapsed_s"] = round(time.perf_counter() - t0, 1)
    if args.json:
        print(json.dumps(result))
        return 0
    layout = args.layout + (" + " + ", ".join(extra) if extra else "")
    print(f"{layout} layout, oracles given exactly what its IMUs show ({', '.join(result['observed'])}), on "
          f"{result['frames']} frames of the held-out subjects {', '.join(result['held_out_subjects'])}; per-joint "
          "RMSE over the 16 non-DIP joints (deg)")
    for name, s in result["oracles"].items():
        print(f"  {name:<50} median {s['median_deg']:5.1f}   worst {s['worst_deg']:5.1f} ({s['worst_joint']})")
    print("bench reconstruction's target for the reduced layout: median <= 8 deg, worst <= 16 deg")
    return 0
