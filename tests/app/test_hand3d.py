"""The 3D hand's skin: a closed, outward-lit mesh of the patient's own size, mirrored for a left hand, posed in
place; and the GL view drawing it (screenshots looked at: out/screenshots/hand3d-*-mesh-*.png)."""

from __future__ import annotations

import numpy as np
import pytest

from app.widgets.hand_mesh import HandMesh, vertex_normals
from glove.hand_model.hand import default_hand, hand_from_size
from glove.hand_model.joints import JOINT_INDEX
from glove.hand_model.kinematics import forward


def fist(deg: float = 75.0) -> np.ndarray:
    a = np.zeros(20)
    for name, i in JOINT_INDEX.items():
        if name.endswith("_flex"):
            a[i] = np.radians(deg)
    return a


def test_the_mesh_normals_point_out_of_the_skin():
    """Vertex normals (rotated from the templates) agree with the normals of the faces around them: the
    faces are wound outward and no part of the palm folds over."""
    mesh = HandMesh(default_hand())
    mesh.pose(fist(40.0))
    geometric = vertex_normals(mesh.vertices.astype(float), mesh.faces.astype(np.int64))
    agree = np.sum(geometric * mesh.normals, axis=1)
    assert np.mean(agree > 0.7) > 0.99
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-5)


def test_the_fingers_end_at_the_fingertips_of_the_hand_model():
    hand = default_hand()
    mesh = HandMesh(hand)
    for posture in (np.zeros(20), fist()):
        mesh.pose(posture)
        tips = forward(hand, posture).fingertip_m[0] * 1000.0
        nearest = np.min(np.linalg.norm(mesh.vertices[None, :, :] - tips[:, None, :], axis=2), axis=1)
        assert nearest.max() < 1.5  # mm: the rounded end of each distal bone is at its tip
    # ... and no part of the open hand's skin reaches beyond its longest finger
    mesh.pose(np.zeros(20))
    assert mesh.vertices[:, 0].max() <= forward(hand, np.zeros(20)).fingertip_m[0, :, 0].max() * 1000.0 + 1.0


def test_a_left_hand_is_the_mirror_image_of_the_right_one():
    left, right = HandMesh(default_hand(side="left")), HandMesh(default_hand(side="right"))
    posture = fist(30.0)
    posture[JOINT_INDEX["index_mcp_abd"]] = np.radians(10.0)
    left.pose(posture)
    right.pose(posture)
    np.testing.assert_allclose(left.vertices, right.vertices * [1.0, -1.0, 1.0], atol=1e-4)
    np.testing.assert_allclose(left.normals, right.normals * [1.0, -1.0, 1.0], atol=1e-5)
    # ... and it is the left hand of forward() (its thumb on the palm frame's -y side, docs/hands.md).
    pose = forward(default_hand(side="left"), posture)
    assert pose.segment_origin_m[0, 2, 1] < 0.0  # the thumb's MCP joint
    for point in np.vstack([pose.fingertip_m[0], pose.segment_origin_m[0, 1:]]) * 1000.0:
        assert np.min(np.linalg.norm(left.vertices - point, axis=1)) < 12.0  # mm: within a bone's radius


def test_the_mesh_is_sized_from_the_hand_length():
    small, large = HandMesh(hand_from_size(150.0)), HandMesh(hand_from_size(210.0))
    for mesh in (small, large):
        mesh.pose(np.zeros(20))
    extent = {m: np.ptp(m.vertices, axis=0) for m in (small, large)}
    np.testing.assert_allclose(extent[large] / extent[small], 210.0 / 150.0, rtol=0.03)


def test_posing_rewrites_the_same_arrays():
    mesh = HandMesh(default_hand())
    vertices, normals = mesh.vertices, mesh.normals
    mesh.pose(np.zeros(20))
    before = vertices.copy()
    mesh.pose(fist())
    assert mesh.vertices is vertices and mesh.normals is normals
    moved = np.linalg.norm(vertices - before, axis=1)
    n_palm = mesh._n_palm
    assert moved[:n_palm].max() == 0.0  # the palm is rigid
    assert np.median(moved[n_palm:]) > 10.0  # mm: the fingers folded


def _hand_pixels(image) -> np.ndarray:
    from PySide6.QtGui import QImage

    rgb = image.convertToFormat(QImage.Format.Format_RGB888)
    a = np.array(rgb.constBits(), dtype=np.uint8).reshape(rgb.height(), rgb.bytesPerLine())[:, : 3 * rgb.width()]
    return a.reshape(rgb.height(), rgb.width(), 3).astype(float)


def test_the_gl_view_draws_the_shaded_mesh_and_updates_it_in_place(qtbot):
    """One mesh item whose arrays are the mesh's own (rewritten in place per frame); the picture is a hand
    filling the view, shaded (not one flat colour), for a left and a right hand."""
    from app.widgets.hand3d import BACKGROUND_RGB, Hand3DView
    from tests.app.test_hands import save_hand

    view = Hand3DView(default_hand(side="left"))
    qtbot.addWidget(view)
    if not view.uses_opengl:
        pytest.skip("no OpenGL on this display (Qt's offscreen platform): run under xvfb-run")
    view.resize(420, 360)
    view.show()
    qtbot.waitExposed(view)
    skin = view._skin
    vertices = skin.vertexes
    assert vertices is skin.mesh.vertices and len(vertices) > 2000
    for side in ("left", "right"):
        view.set_hand(default_hand(side=side))
        skin = view._skin
        vertices = skin.mesh.vertices
        for name, posture in (("open", np.zeros(20)), ("fist", fist())):
            view.set_angles(posture, force=True)
            assert skin.vertexes is vertices  # the same array, rewritten
            grey = save_hand(view, f"hand3d-{side}-mesh-{name}", qtbot)
            picture = _hand_pixels(view.grab_image())
            hand = np.any(np.abs(picture - np.array(BACKGROUND_RGB)) > 12.0, axis=2)
            assert 0.08 < hand.mean() < 0.7, f"{side} {name}: the hand covers {hand.mean():.0%} of the view"
            # Skin-coloured (red above blue) and shaded: a spread of brightness over the hand.
            assert picture[hand][:, 0].mean() > picture[hand][:, 2].mean() + 30.0
            assert np.std(grey[hand]) > 10.0


def test_the_camera_is_fitted_to_the_hands_size():
    from app.widgets.hand3d import camera_for

    _, small = camera_for(hand_from_size(150.0))
    _, large = camera_for(hand_from_size(210.0))
    assert large / small == pytest.approx(210.0 / 150.0, rel=0.05)  # the camera is fitted to the hand's size


def _hc_picture_checks(picture: np.ndarray, where: str) -> None:
    """A high-contrast hand: a white background, a hand in greys (no skin colour), outlined in black."""
    from app.widgets.hand3d import HC_BACKGROUND_RGB

    corners = np.array([picture[0, 0], picture[0, -1], picture[-1, 0], picture[-1, -1]])
    np.testing.assert_array_equal(corners, np.tile(HC_BACKGROUND_RGB, (4, 1)))
    hand = np.any(np.abs(picture - np.array(HC_BACKGROUND_RGB)) > 12.0, axis=2)
    assert 0.05 < hand.mean() < 0.7, f"{where}: the hand covers {hand.mean():.0%} of the view"
    pixels = picture[hand]
    assert np.abs(pixels[:, 0] - pixels[:, 2]).mean() < 6.0, f"{where}: not greys"  # no colour to tell it by
    black = np.all(pixels < 60.0, axis=1).mean()
    assert 0.03 < black < 0.5, f"{where}: {black:.1%} of the hand is its black outline"


def test_the_high_contrast_hand_is_grey_on_white_outlined_in_black(qtbot, monkeypatch):
    """In high contrast the GL hand (and the projected one without OpenGL) is drawn on white in greys with a
    black outline, and back in skin colours on the normal background when it is turned off (looked at:
    out/screenshots/hand3d-hc-*.png)."""
    from app.widgets.hand3d import BACKGROUND_RGB, Hand3DView
    from tests.app.conftest import SCREENSHOTS
    from tests.app.test_hands import save_hand

    view = Hand3DView(default_hand(side="right"), high_contrast=True)
    qtbot.addWidget(view)
    view.resize(420, 360)
    view.show()
    qtbot.waitExposed(view)
    if view.uses_opengl:
        for name, posture in (("open", np.zeros(20)), ("fist", fist())):
            view.set_angles(posture, force=True)
            save_hand(view, f"hand3d-hc-mesh-{name}", qtbot)
            _hc_picture_checks(_hand_pixels(view.grab_image()), name)
        view.set_high_contrast(False)
        save_hand(view, "hand3d-hc-off", qtbot)
        picture = _hand_pixels(view.grab_image())
        np.testing.assert_array_equal(picture[0, 0], BACKGROUND_RGB)
        hand = np.any(np.abs(picture - np.array(BACKGROUND_RGB)) > 12.0, axis=2)
        assert picture[hand][:, 0].mean() > picture[hand][:, 2].mean() + 30.0  # skin again
    # The projected fallback, where there is no OpenGL.
    monkeypatch.setenv("GLOVE_REHAB_NO_GL", "1")
    flat = Hand3DView(default_hand(side="left"), high_contrast=True)
    qtbot.addWidget(flat)
    flat.resize(420, 360)
    flat.show()
    qtbot.waitExposed(flat)
    assert not flat.uses_opengl
    flat.set_angles(fist(40.0), force=True)
    image = flat.grab_image()
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    image.save(str(SCREENSHOTS / "hand3d-hc-projected.png"))
    _hc_picture_checks(_hand_pixels(image), "projected")
