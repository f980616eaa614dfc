"""The skin of the 3D hand: a shaded triangle mesh of the palm and of every phalanx, posed from joint angles.

Each of the 15 bones (thumb metacarpal to little distal) is a tapered capsule in its own segment frame
(x along the bone from its proximal joint, ``glove.kinematics``), slightly flatter than wide, thicker at its
base, with a rounded end that reaches the fingertip on the distal bones and overlaps the next bone's base
elsewhere, so that a finger reads as one continuous finger that bends at its joints. The palm is a rounded
slab through the wrist, the thenar and hypothenar sides and the four knuckles, domed on the back. All sizes
are fractions of the hand's own breadth, so a bigger hand is a bigger mesh.

Posing is a rigid transform per bone of vertices and normals built once per hand (:class:`HandMesh`):
vertices ``o + R v`` and normals ``R n`` from :func:`glove.kinematics.forward`, a few thousand multiply-adds
per frame, written into preallocated arrays (the GL buffers are then rewritten in place, never rebuilt).
The mesh is built for the right hand and mirrored (palm-frame y negated) for a left one, which is exactly how
``forward`` mirrors a left hand (``docs/hands.md``); normals are mirrored with it and stay outward.

Qt-free: numpy only, millimetres in the palm frame (x distal, y radial on a right hand, z dorsal).
"""

from __future__ import annotations

import numpy as np

from glove.hand_model.hand import Hand
from glove.hand_model.joints import DIGIT_SEGMENTS, DIGITS, SEGMENT_INDEX
from glove.hand_model.kinematics import forward

AROUND = 18  # vertices around a bone
CAP_RINGS = 5  # rings in each rounded end of a bone
PALM_OUTLINE = 56  # vertices around the palm
FLATTEN = 0.86  # a finger's depth (dorsal-palmar) over its width

SKIN_RGBA = (0.93, 0.74, 0.60, 1.0)
NAIL_RGBA = (0.97, 0.86, 0.82, 1.0)
# High contrast: a pale grey hand (outlined in black by its shader, app.widgets.hand3d) with white nails, on white.
HC_SKIN_RGBA = (0.78, 0.78, 0.78, 1.0)
HC_NAIL_RGBA = (1.0, 1.0, 1.0, 1.0)

# Radii (fraction of the hand breadth) at the base and at the end of each bone, proximal to distal; the
# thumb metacarpal is thick at its base, where it makes the ball of the thumb.
_FINGER_RADII = ((0.110, 0.100), (0.098, 0.090), (0.088, 0.078))
_THUMB_RADII = ((0.150, 0.122), (0.125, 0.112), (0.112, 0.096))
_DIGIT_SCALE = {"thumb": 1.0, "index": 1.0, "middle": 1.03, "ring": 0.96, "little": 0.84}
_MIRROR = np.array([1.0, -1.0, 1.0])


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit vertex normals (V, 3): the area-weighted mean of the adjacent faces' normals (faces wound
    counter-clockwise seen from outside, so that the normals point out)."""
    v = vertices[faces]
    face_n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])  # length: twice the area
    n = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(n, faces[:, k], face_n)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(length > 0.0, length, 1.0)


def grid_faces(rings: int, around: int, offset: int = 0) -> np.ndarray:
    """Triangles (2 (rings-1) around, 3) of a tube of ``rings`` closed rings of ``around`` vertices, vertex
    ``offset + r * around + i``; counter-clockwise seen from outside when ring index grows along the
    tube's axis and ``i`` turns positively about it."""
    r, i = np.meshgrid(np.arange(rings - 1), np.arange(around), indexing="ij")
    a = r * around + i
    b = r * around + (i + 1) % around
    c = a + around
    d = b + around
    quads = np.stack([a, c, d, b], axis=-1).reshape(-1, 4)
    return offset + np.vstack([quads[:, [0, 2, 1]], quads[:, [0, 3, 2]]]).astype(np.int64)


def capsule(length_mm: float, r0_mm: float, r1_mm: float, to_tip: bool) -> tuple[np.ndarray, np.ndarray]:
    """A tapered capsule along +x from its base joint (0) towards the next joint at ``length_mm``:
    ``(vertices (V, 3), faces (F, 3))`` mm. ``to_tip``: the rounded end stops at ``length_mm`` (a
    fingertip); otherwise it reaches past it, under the next bone's base."""
    end = length_mm - r1_mm if to_tip else length_mm
    end = max(end, 0.2 * length_mm)
    theta = np.linspace(-np.pi / 2, 0.0, CAP_RINGS, endpoint=False)[1:]  # the pole itself is left out
    x = np.r_[r0_mm * np.sin(theta), 0.0, end, end + r1_mm * np.sin(-theta[::-1])]
    radius = np.r_[r0_mm * np.cos(theta), r0_mm, r1_mm, r1_mm * np.cos(-theta[::-1])]
    alpha = np.linspace(0.0, 2.0 * np.pi, AROUND, endpoint=False)
    ring = np.stack([np.zeros_like(alpha), np.cos(alpha), FLATTEN * np.sin(alpha)], axis=1)  # about +x
    body = (ring[None, :, :] * radius[:, None, None]) + np.stack([x, 0 * x, 0 * x], axis=1)[:, None, :]
    poles = np.array([[-r0_mm, 0.0, 0.0], [end + r1_mm, 0.0, 0.0]])
    vertices = np.vstack([body.reshape(-1, 3), poles])
    n_rings = x.size
    faces = [grid_faces(n_rings, AROUND)]
    first, last = n_rings * AROUND, n_rings * AROUND + 1
    i = np.arange(AROUND)
    j = (i + 1) % AROUND
    faces.append(np.stack([np.full(AROUND, first), j, i], axis=1))  # the base's pole (ring 0 around -x)
    k = (n_rings - 1) * AROUND
    faces.append(np.stack([np.full(AROUND, last), k + i, k + j], axis=1))
    return vertices, np.vstack(faces)


def _smooth_closed(points: np.ndarray, n: int) -> np.ndarray:
    """``n`` points on the closed Catmull-Rom spline through ``points`` (P, 2)."""
    p = np.asarray(points, dtype=float)
    m = p.shape[0]
    u = np.linspace(0.0, m, n, endpoint=False)
    k = np.floor(u).astype(int)
    t = (u - k)[:, None]
    p0, p1, p2, p3 = p[(k - 1) % m], p[k % m], p[(k + 1) % m], p[(k + 2) % m]
    return 0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t**2
                  + (-p0 + 3 * p1 - 3 * p2 + p3) * t**3)


def palm_outline_mm(hand: Hand) -> np.ndarray:
    """The palm's outline (PALM_OUTLINE, 2) in the right hand's palm x-y plane, mm, counter-clockwise seen
    from the back of the hand (+z): wrist, ulnar side, the knuckles from little to index, the thenar side."""
    b = hand.hand_breadth_m * 1000.0
    mcp = {d: np.asarray(hand.mcp_position_m[d][:2]) * 1000.0 for d in DIGITS}
    r = _FINGER_RADII[0][0] * b
    control = np.array([
        (-0.02 * b, -0.27 * b),  # wrist, ulnar
        (0.30 * b, -0.42 * b),  # hypothenar
        (mcp["little"][0] - 0.05 * b, mcp["little"][1] - 0.9 * r * _DIGIT_SCALE["little"]),
        (mcp["little"][0] + 0.25 * r, mcp["little"][1]),
        (mcp["ring"][0] + 0.3 * r, mcp["ring"][1]),
        (mcp["middle"][0] + 0.3 * r, mcp["middle"][1]),
        (mcp["index"][0] + 0.3 * r, mcp["index"][1]),
        (mcp["index"][0] - 0.06 * b, mcp["index"][1] + 0.9 * r),
        (0.42 * b, 0.40 * b),  # the web of the thumb
        (0.12 * b, 0.36 * b),  # thenar
        (-0.02 * b, 0.25 * b),  # wrist, radial
    ])
    return _smooth_closed(control, PALM_OUTLINE)


def palm_mesh(hand: Hand) -> tuple[np.ndarray, np.ndarray]:
    """The palm as a closed rounded slab, domed on the back: ``(vertices (V, 3), faces (F, 3))`` mm, in the
    right hand's palm frame."""
    b = hand.hand_breadth_m * 1000.0
    outline = palm_outline_mm(hand)
    centre = outline.mean(axis=0)
    edge = 0.12 * b  # radius of the rounded rim, in the palm's plane
    top, bottom = 0.09 * b, -0.14 * b  # the back (knuckles at z = 0) and the palm's side
    dome = 0.04 * b
    # Rings from the back's centre out to the rim, round it, and back in on the palmar side: (scale of the
    # inner outline about its centre, rim offset as a fraction of ``edge``, z).
    phi = np.linspace(np.pi / 2, -np.pi / 2, 9)
    zc = 0.5 * (top + bottom)
    half = np.where(phi > 0, top - zc, zc - bottom)
    rings = [(s, 0.0, top + dome * (1.0 - s**2)) for s in (0.0, 0.35, 0.6, 0.8, 0.93)]
    rings += [(1.0, float(np.cos(p)), float(zc + h * np.sin(p))) for p, h in zip(phi, half)]
    rings += [(s, 0.0, bottom - 0.4 * dome * (1.0 - s**2)) for s in (0.93, 0.8, 0.6, 0.35, 0.0)]
    # The inner outline: the outline pulled in by ``edge`` towards the centre, along the rays from it (the
    # outline is star-shaped about its centre, so the rings never fold over, as offsets along the
    # outline's normals did in its concave bends).
    ray = outline - centre
    inner = centre + ray * (1.0 - edge / np.linalg.norm(ray, axis=1, keepdims=True))
    vertices = []
    for s, e, z in rings:
        xy = centre + s * (inner - centre) + e * (outline - inner)
        vertices.append(np.column_stack([xy, np.full(len(xy), z)]))
    vertices = np.vstack(vertices)
    # Ring index grows from the back towards the palm (against +z) and i turns counter-clockwise about +z:
    # grid_faces' winding is then outward-clockwise, so every face is flipped.
    faces = grid_faces(len(rings), PALM_OUTLINE)[:, ::-1]
    return vertices, faces


def _bone_radii(digit: str, k: int, b: float) -> tuple[float, float]:
    r0, r1 = (_THUMB_RADII if digit == "thumb" else _FINGER_RADII)[k]
    s = _DIGIT_SCALE[digit] * b
    return r0 * s, r1 * s


class HandMesh:
    """The whole hand's mesh for one :class:`glove.hand.Hand`, posed by :meth:`pose`.

    Attributes
    ----------
    faces : (F, 3) uint32
        Triangles; the palm's first, then the bones' in :data:`glove.joints.SEGMENT_NAMES` order.
    colors : (V, 4) float32
        Skin, and a nail on the back of each fingertip (pale grey and white when ``high_contrast``).
    vertices, normals : (V, 3) float32
        The posture last given to :meth:`pose`, mm in the palm frame of ``hand.side``; rewritten in place.
    """

    def __init__(self, hand: Hand, high_contrast: bool = False):
        self.hand = hand
        skin_rgba, nail_rgba = (HC_SKIN_RGBA, HC_NAIL_RGBA) if high_contrast else (SKIN_RGBA, NAIL_RGBA)
        right = hand.with_side("right")
        self._right = right
        b = hand.hand_breadth_m * 1000.0
        zero = forward(right, np.zeros(20))
        origin = zero.segment_origin_m[0] * 1000.0
        tips = zero.fingertip_m[0] * 1000.0
        rot0 = zero.segment_rotation[0]
        palm_v, palm_f = palm_mesh(right)
        self._palm_vertices = palm_v
        self._palm_normals = vertex_normals(palm_v, palm_f)
        self._palm_normals[:PALM_OUTLINE] = [0.0, 0.0, 1.0]  # the rings that close the back and the palm: one point
        self._palm_normals[-PALM_OUTLINE:] = [0.0, 0.0, -1.0]
        templates, normals, faces, colours, segments = [], [], [palm_f], [np.tile(skin_rgba, (len(palm_v), 1))], []
        offset = len(palm_v)
        for k, digit in enumerate(DIGITS):
            segs = DIGIT_SEGMENTS[digit]
            ends = [origin[SEGMENT_INDEX[s]] for s in segs[1:]] + [tips[k]]
            for i, seg in enumerate(segs):
                j = SEGMENT_INDEX[seg]
                length = float(np.linalg.norm(ends[i] - origin[j]))
                r0, r1 = _bone_radii(digit, i, b)
                v, f = capsule(length, r0, r1, to_tip=i == len(segs) - 1)
                n = vertex_normals(v, f)
                n[-2:] = [[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]  # the poles
                c = np.tile(skin_rgba, (len(v), 1))
                if i == len(segs) - 1:  # the nail: on the back of the bone's far half
                    dorsal = rot0[j].T @ np.array([0.0, 0.0, 1.0])  # the back of the hand, in the bone's frame
                    on_back = (v @ dorsal > 0.45 * r1) & (v[:, 0] > 0.45 * length)
                    c[on_back] = nail_rgba
                templates.append(v)
                normals.append(n)
                faces.append(f + offset)
                colours.append(c)
                segments.append(j)
                offset += len(v)
        sizes = {len(t) for t in templates}
        # Every bone has the same number of vertices (same rings), so the posing is one batched product.
        assert len(sizes) == 1
        self._templates = np.stack(templates)  # (15, Vb, 3)
        self._template_normals = np.stack(normals)
        self._segments = np.asarray(segments)
        self.faces = np.vstack(faces).astype(np.uint32)
        self.colors = np.vstack(colours).astype(np.float32)
        n_vertices = offset
        self.vertices = np.zeros((n_vertices, 3), dtype=np.float32)
        self.normals = np.zeros((n_vertices, 3), dtype=np.float32)
        self._n_palm = len(palm_v)
        self._sign = _MIRROR if hand.side == "left" else np.ones(3)
        self.vertices[: self._n_palm] = palm_v * self._sign
        self.normals[: self._n_palm] = self._palm_normals * self._sign

    def pose(self, angles_rad: np.ndarray) -> None:
        """Pose the bones for joint angles (20,) rad: :attr:`vertices` and :attr:`normals` rewritten."""
        p = forward(self._right, angles_rad)
        rot = p.segment_rotation[0][self._segments]  # (15, 3, 3) palm <- bone
        origin = p.segment_origin_m[0][self._segments] * 1000.0
        rot_t = rot.transpose(0, 2, 1)  # row vectors: v R^T
        v = self._templates @ rot_t + origin[:, None, :]
        n = self._template_normals @ rot_t
        self.vertices[self._n_palm:] = (v * self._sign).reshape(-1, 3)
        self.normals[self._n_palm:] = (n * self._sign).reshape(-1, 3)
