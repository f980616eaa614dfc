"""A live 3D hand: the patient's hand model as a shaded skin, posed from joint angles with
:func:`glove.kinematics.forward`.

The hand is a smooth-shaded triangle mesh (:mod:`app.widgets.hand_mesh`): a tapered capsule per phalanx
with a nail on each fingertip, and a rounded, domed palm through the wrist, the ball of the thumb and the
knuckles, lit by a key light from above the viewer and a weak fill (a shader of its own: diffuse, a soft
highlight and a rim), so that it reads as a hand, not as a diagram. Only the angles come from the engine;
the geometry is the patient's hand model (lengths and breadth), so a bigger hand looks bigger, and the
camera is fitted to it.

The hand drawn is the hand measured, as its owner sees it. :func:`glove.kinematics.forward` gives a left
hand as the mirror image of the right one (the thumb on the palm frame's -y side, ``docs/hands.md``), the
mesh is mirrored the same way, and the camera is mirrored with it (:func:`camera_azimuth_deg`: the same
angle on the other side of the palm's x-z plane): looking over the back of their own hand, palm down,
fingers away, a patient sees a right hand with its thumb on the left of the screen and a left hand with its
thumb on the right, each the mirror image of the other (the lights sit on the screen's vertical midline, so
the shading mirrors too).

Drawing cost. The OpenGL view is a :class:`QOpenGLWindow` in a window container, not a ``QOpenGLWidget``: a
``QOpenGLWidget`` anywhere in a window (even on a hidden page) makes Qt compose the *whole* window through
OpenGL on every repaint, which under software OpenGL (Xvfb, remote desktops, old graphics drivers) cost the
live-joints plot a quarter of its frame rate. The window container keeps the rest of the window on plain
raster drawing. The mesh is one item, one draw call: a frame rewrites its vertex and normal arrays in place
(a rigid transform per bone) and the GL buffers with them (same size, ``write``, never reallocated); faces
and colours are uploaded once per hand.

High contrast (``UI_HIGH_CONTRAST``, :meth:`Hand3DView.set_high_contrast`): a pale grey hand on white, shaded
in three flat steps and outlined in black where its surface turns away from the viewer (the silhouette, and a
finger folded over the palm), so that its shape does not depend on soft shades a patient with low vision may not
see; the projected fallback draws black outlines round its bones and palm in the same way.
"""

from __future__ import annotations

import os

import numpy as np
from PySide6.QtCore import QPointF, Qt
from PySide6.QtGui import QColor, QGuiApplication, QPainter, QPen, QPolygonF, QSurfaceFormat
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

from app.widgets.hand_mesh import HandMesh
from glove.hand_model.hand import Hand, default_hand
from glove.hand_model.joints import DIGIT_SEGMENTS, DIGITS, SEGMENT_INDEX
from glove.hand_model.kinematics import forward

# The projected fallback's colours (no OpenGL): a thick-line figure over a see-through palm.
BONE_RGBA = (0.86, 0.62, 0.45, 1.0)  # skin, a shade darker than the palm so the fingers stand out on it
PALM_RGBA = (0.96, 0.82, 0.68, 0.75)  # see-through enough that fingers folded under it (a fist) show
JOINT_RGBA = (0.20, 0.25, 0.35, 1.0)
BACKGROUND_RGB = (246, 246, 242)
HC_BACKGROUND_RGB = (255, 255, 255)
HC_BONE_RGBA = (0.78, 0.78, 0.78, 1.0)  # the high-contrast fallback: pale grey bones in black outlines
HC_PALM_RGBA = (1.0, 1.0, 1.0, 0.6)
HC_LINE_RGBA = (0.0, 0.0, 0.0, 1.0)

# The camera: above the back of the hand and behind the wrist, a little to the thumb side, where the patient's
# own eyes are: the fingers point away from the viewer, and a fist shows the knuckles and the folded fingers.
CAMERA_ELEVATION_DEG = 50.0
# Around the palm z (dorsal) axis from its x (distal) axis: 90 is the thumb side, 180 the wrist (a right
# hand's; a left hand's camera is its mirror image, -165).
CAMERA_AZIMUTH_DEG = 165.0
CAMERA_FOV_DEG = 30.0  # narrow: less perspective, so the thumb nearest the camera is not drawn oversized
FIT_MARGIN = 0.92  # of the bounding sphere of the open and the closed hand (a loose bound): the hand fills the view


def hand_lines(hand: Hand, angles_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Segments of one posture (20,), in mm in the palm frame: what the projected fallback draws and what the
    camera is fitted to.

    Returns ``(bones (2B, 3), palm (P, 3), joints (M, 3))``: bones as pairs of points (``GLLinePlotItem``
    mode ``lines``), the palm outline as a closed polygon (wrist, thumb base, index, middle, ring and little
    knuckles), joints as points.
    """
    pose = forward(hand, angles_rad)
    origin = pose.segment_origin_m[0] * 1000.0
    tips = pose.fingertip_m[0] * 1000.0
    bones, knuckles = [], []
    for k, digit in enumerate(DIGITS):
        segs = DIGIT_SEGMENTS[digit]
        points = [origin[SEGMENT_INDEX[s]] for s in segs] + [tips[k]]
        knuckles.append(points[0])
        for a, b in zip(points[:-1], points[1:]):
            bones += [a, b]
    wrist = origin[SEGMENT_INDEX["palm"]]
    palm = np.asarray([wrist] + knuckles)  # wrist, thumb base, index ... little knuckles
    joints = np.vstack([origin[1:], tips])
    return np.asarray(bones), palm, joints


def camera_for(hand: Hand, aspect: float = 1.0) -> tuple[np.ndarray, float]:
    """(centre (3,) mm, distance mm) that frame ``hand`` flat and in a fist, with :data:`FIT_MARGIN`, in a
    view ``aspect`` (height / width) times as tall as it is wide: the camera's field of view is its width's
    (pyqtgraph's), so a wide, low view narrows it vertically and the camera steps back."""
    from glove.hand_model.joints import JOINT_INDEX

    flat = np.vstack(hand_lines(hand, np.zeros(20))[::2])
    fist = np.zeros(20)
    for name, i in JOINT_INDEX.items():
        if name.endswith("_flex"):
            fist[i] = np.radians(80.0)
    closed = np.vstack(hand_lines(hand, fist)[::2])
    points = np.vstack([flat, closed])
    # Halfway between the open and the closed hand's middles: the long thumb of the open hand alone
    # pushed a fist off to one side of the view.
    centre = ((flat.min(axis=0) + flat.max(axis=0)) / 2.0 + (closed.min(axis=0) + closed.max(axis=0)) / 2.0) / 2.0
    radius = float(np.max(np.linalg.norm(points - centre, axis=1)))
    half = np.arctan(np.tan(np.radians(CAMERA_FOV_DEG) / 2.0) * min(1.0, max(aspect, 1e-3)))
    distance = FIT_MARGIN * radius / np.sin(half)
    return centre, distance


def camera_azimuth_deg(hand: Hand) -> float:
    """The camera's azimuth for ``hand``: :data:`CAMERA_AZIMUTH_DEG` for a right hand, mirrored for a left one
    (its thumb is on the palm frame's -y side), so each is seen from its thumb side and the wrist."""
    return CAMERA_AZIMUTH_DEG if getattr(hand, "side", "right") == "right" else -CAMERA_AZIMUTH_DEG


def project_to_screen(points_mm: np.ndarray, hand: Hand) -> np.ndarray:
    """(N, 2) screen coordinates (right, up; mm, orthographic) of palm-frame points as ``hand``'s camera sees
    them: what the drawing shows, for checking it (a left hand's thumb must be on the right)."""
    return np.asarray(points_mm, dtype=float) @ view_axes(azimuth_deg=camera_azimuth_deg(hand)).T


def view_axes(elevation_deg: float = CAMERA_ELEVATION_DEG, azimuth_deg: float = CAMERA_AZIMUTH_DEG) -> np.ndarray:
    """(2, 3): the screen's right and up directions in the palm frame for the camera angles (pyqtgraph's)."""
    el, az = np.radians(elevation_deg), np.radians(azimuth_deg)
    right = np.array([-np.sin(az), np.cos(az), 0.0])
    up = np.array([-np.sin(el) * np.cos(az), -np.sin(el) * np.sin(az), np.cos(el)])
    return np.vstack([right, up])


def opengl_usable() -> bool:
    """Whether this display can give an OpenGL context (not on Qt's offscreen platform; ``GLOVE_REHAB_NO_GL=1``)."""
    if os.environ.get("GLOVE_REHAB_NO_GL", "") not in ("", "0"):
        return False
    return QGuiApplication.platformName() not in ("offscreen", "minimal", "vnc")


class _ProjectedHand(QWidget):
    """The same hand drawn with QPainter from the same camera (orthographic), where OpenGL is not available."""

    def __init__(self, centre: np.ndarray, extent_mm: float, azimuth_deg: float = CAMERA_AZIMUTH_DEG,
                 parent: QWidget | None = None):
        super().__init__(parent)
        self.lines: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self.high_contrast = False
        self.setMinimumSize(320, 260)
        self.centre, self.extent_mm = centre, extent_mm
        self._axes = view_axes(azimuth_deg=azimuth_deg)

    def set_azimuth(self, azimuth_deg: float) -> None:
        self._axes = view_axes(azimuth_deg=azimuth_deg)

    def set_lines(self, bones, palm, joints) -> None:
        self.lines = (bones, palm, joints)
        self.update()

    def paintEvent(self, _event) -> None:
        p = QPainter(self)
        p.setRenderHint(QPainter.RenderHint.Antialiasing)
        hc = self.high_contrast
        p.fillRect(self.rect(), QColor(*(HC_BACKGROUND_RGB if hc else BACKGROUND_RGB)))
        if self.lines is not None:
            scale = min(self.width(), self.height()) / self.extent_mm
            cx, cy = self.width() / 2, self.height() / 2

            def project(points):
                q = (np.asarray(points) - self.centre) @ self._axes.T
                return [QPointF(cx + scale * x, cy - scale * y) for x, y in q]

            bones, palm, joints = self.lines
            line_rgba = HC_LINE_RGBA if hc else JOINT_RGBA
            p.setPen(QPen(QColor.fromRgbF(*line_rgba), 4 if hc else 2))
            p.setBrush(QColor.fromRgbF(*(HC_PALM_RGBA if hc else PALM_RGBA)))
            p.drawPolygon(QPolygonF(project(palm)))
            q = project(bones)
            width = 11 * scale
            # High contrast: each bone a black stroke with a pale one inside it, so that it is outlined in black.
            strokes = ((HC_LINE_RGBA, width + 6), (HC_BONE_RGBA, width)) if hc else ((BONE_RGBA, width),)
            for rgba, w in strokes:
                p.setPen(QPen(QColor.fromRgbF(*rgba), w, Qt.PenStyle.SolidLine, Qt.PenCapStyle.RoundCap))
                for a, b in zip(q[0::2], q[1::2]):
                    p.drawLine(a, b)
            p.setPen(Qt.PenStyle.NoPen)
            p.setBrush(QColor.fromRgbF(*line_rgba))
            for q in project(joints):
                p.drawEllipse(q, 4, 4)
        p.end()


def _gl_window_class():
    """Pyqtgraph's 3D view as a :class:`QOpenGLWindow` (its mixin holds the camera and the items)."""
    from pyqtgraph.opengl.GLViewWidget import GLViewMixin
    from PySide6.QtOpenGL import QOpenGLWindow

    class HandGLWindow(GLViewMixin, QOpenGLWindow):
        def devicePixelRatioF(self) -> float:  # the mixin asks a widget's name for it
            return float(self.devicePixelRatio())

    return HandGLWindow


# GL windows whose containers are alive. The container owns its window in C++, but the Python wrapper that
# created the window would delete it when the last Python reference went (a widget's wrapper, and with it
# ``self.gl``, can be collected while the widget lives on), leaving the container a dangling window: the
# program then crashed on exit. The reference is dropped only once the container (and its window) is gone.
_LIVE_GL_WINDOWS: set = set()


def _keep_until_destroyed(window, container: QWidget) -> None:
    _LIVE_GL_WINDOWS.add(window)
    container.destroyed.connect(lambda *_args, w=window: _LIVE_GL_WINDOWS.discard(w))


# Lights in view space (x right, y up, z towards the viewer), on the screen's vertical midline so that a left
# hand's picture is the right hand's mirror image, shading and all.
_SKIN_VERTEX = """
uniform mat4 u_mvp;
uniform mat3 u_normal;
attribute vec4 a_position;
attribute vec3 a_normal;
attribute vec4 a_color;
varying vec4 v_color;
varying vec3 v_normal;
void main() {
    v_normal = u_normal * a_normal;
    v_color = a_color;
    gl_Position = u_mvp * a_position;
}
"""
_SKIN_FRAGMENT = """
#ifdef GL_ES
precision mediump float;
#endif
varying vec4 v_color;
varying vec3 v_normal;
void main() {
    vec3 n = normalize(v_normal);
    vec3 key = normalize(vec3(0.0, 0.75, 0.66));
    vec3 fill = normalize(vec3(0.0, -0.5, 0.87));
    float diffuse = 0.62 * max(dot(n, key), 0.0) + 0.22 * max(dot(n, fill), 0.0);
    float highlight = 0.10 * pow(max(dot(n, normalize(key + vec3(0.0, 0.0, 1.0))), 0.0), 20.0);
    float rim = 0.10 * pow(1.0 - max(n.z, 0.0), 3.0);
    vec3 rgb = v_color.rgb * (0.34 + diffuse) + vec3(highlight + rim);
    gl_FragColor = vec4(min(rgb, vec3(1.0)), v_color.a);
}
"""
# High contrast: three flat steps of light (no soft shade to tell apart) and black where the surface turns away
# from the viewer: the outline of the hand and of every finger in front of another part of it.
HC_OUTLINE = 0.30  # |view-space normal . towards viewer| below which a fragment is outline
_HC_SKIN_FRAGMENT = """
#ifdef GL_ES
precision mediump float;
#endif
varying vec4 v_color;
varying vec3 v_normal;
void main() {
    vec3 n = normalize(v_normal);
    if (abs(n.z) < %(outline).2f) {
        gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    float light = max(dot(n, normalize(vec3(0.0, 0.75, 0.66))), 0.0);
    float step_ = light > 0.75 ? 1.0 : (light > 0.35 ? 0.85 : 0.62);
    gl_FragColor = vec4(min(v_color.rgb * step_, vec3(1.0)), v_color.a);
}
""" % {"outline": HC_OUTLINE}
# ... and round the whole hand and each finger a black line of its own: the skin's back faces, pushed out along
# their normals by HULL_MM and drawn black (the "inverted hull"), show as a rim wherever the skin is in front of
# something farther away (the background, the palm under a folded finger).
HULL_MM = 1.8
_HULL_VERTEX = """
uniform mat4 u_mvp;
attribute vec4 a_position;
attribute vec3 a_normal;
void main() {
    gl_Position = u_mvp * vec4(a_position.xyz + %(hull).2f * a_normal, 1.0);
}
""" % {"hull": HULL_MM}
_HULL_FRAGMENT = """
#ifdef GL_ES
precision mediump float;
#endif
void main() {
    gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0);
}
"""


def _skin_item_class():
    """A :class:`pyqtgraph.opengl.GLMeshItem` drawing a :class:`HandMesh` whose arrays it owns: posing
    rewrites them in place and marks only positions and normals for upload (pyqtgraph's own
    ``setMeshData`` would rebuild a MeshData and recompute normals in Python on every frame)."""
    from pyqtgraph.opengl import GLMeshItem, shaders
    from pyqtgraph.opengl.items.GLMeshItem import DirtyFlag

    program = shaders.ShaderProgram("glove_rehab_skin", [
        shaders.VertexShader(_SKIN_VERTEX), shaders.FragmentShader(_SKIN_FRAGMENT)])
    hc_program = shaders.ShaderProgram("glove_rehab_skin_hc", [
        shaders.VertexShader(_SKIN_VERTEX), shaders.FragmentShader(_HC_SKIN_FRAGMENT)])
    hull_program = shaders.ShaderProgram("glove_rehab_hull", [
        shaders.VertexShader(_HULL_VERTEX), shaders.FragmentShader(_HULL_FRAGMENT)])
    from OpenGL import GL

    hull_options = {GL.GL_DEPTH_TEST: True, GL.GL_BLEND: False, GL.GL_CULL_FACE: True, "glCullFace": (GL.GL_FRONT,)}

    class SkinItem(GLMeshItem):
        def __init__(self, mesh: HandMesh, high_contrast: bool = False):
            super().__init__(smooth=True, computeNormals=False, shader=program, glOptions="opaque")
            self.set_mesh(mesh)
            self.set_high_contrast(high_contrast)

        def set_high_contrast(self, on: bool) -> None:
            """The high-contrast shader (flat steps, black outline) or the soft one."""
            self.setShader(hc_program if on else program)

        def set_mesh(self, mesh: HandMesh) -> None:
            """Draw ``mesh`` (another hand): every buffer uploaded again at the next paint."""
            self.mesh = mesh
            self.vertexes, self.normals = mesh.vertices, mesh.normals
            self.faces, self.colors = mesh.faces, mesh.colors
            self._dirty = DirtyFlag.POSITION | DirtyFlag.NORMAL | DirtyFlag.COLOR | DirtyFlag.FACES
            self.update()

        def pose(self, angles_rad: np.ndarray) -> None:
            self.mesh.pose(angles_rad)
            self._dirty |= DirtyFlag.POSITION | DirtyFlag.NORMAL
            self.update()

        def parseMeshData(self):
            dirty, self._dirty = self._dirty, DirtyFlag(0)
            return dirty

    class HullItem(SkinItem):
        """The black outline of a :class:`SkinItem`'s mesh (high contrast): its back faces, pushed out."""

        def __init__(self, mesh: HandMesh):
            GLMeshItem.__init__(self, smooth=True, computeNormals=False, shader=hull_program, glOptions=hull_options)
            self.set_mesh(mesh)

        def set_high_contrast(self, on: bool) -> None:
            pass  # drawn in high contrast only (Hand3DView adds and removes it)

        def posed(self) -> None:
            """Its mesh (the skin's) was posed: positions and normals uploaded again."""
            self._dirty |= DirtyFlag.POSITION | DirtyFlag.NORMAL
            self.update()

    SkinItem.Hull = HullItem
    return SkinItem


class Hand3DView(QWidget):
    """A 3D view of the hand; :meth:`set_angles` redraws it (call it from the GUI's frame timer)."""

    def __init__(self, hand: Hand | None = None, parent: QWidget | None = None, high_contrast: bool = False):
        super().__init__(parent)
        self.hand = hand or default_hand()
        self.high_contrast = bool(high_contrast)
        self.caption = QLabel("")
        self.caption.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self._last: np.ndarray | None = None
        centre, distance = camera_for(self.hand)
        if not opengl_usable():
            self.gl = None
            self.view = _ProjectedHand(centre, 2.0 * distance * np.tan(np.radians(CAMERA_FOV_DEG) / 2.0),
                                       camera_azimuth_deg(self.hand))
            self.uses_opengl = False
        else:
            self.uses_opengl = True
            self.gl = _gl_window_class()()
            fmt = QSurfaceFormat.defaultFormat()
            fmt.setDepthBufferSize(24)  # a window's default format has none: nearer bones must hide farther ones
            self.gl.setFormat(fmt)
            self.gl.setBackgroundColor(HC_BACKGROUND_RGB if self.high_contrast else BACKGROUND_RGB)
            self.gl.opts["fov"] = CAMERA_FOV_DEG
            self.view = QWidget.createWindowContainer(self.gl, self)
            _keep_until_destroyed(self.gl, self.view)
            self.view.setFocusPolicy(Qt.FocusPolicy.NoFocus)  # keyboard focus stays on the controls
            skin_class = _skin_item_class()
            self._skin = skin_class(HandMesh(self.hand, self.high_contrast), self.high_contrast)
            self._hull = skin_class.Hull(self._skin.mesh)  # the black outline, in the view in high contrast only
            self.gl.addItem(self._skin)
            if self.high_contrast:
                self.gl.addItem(self._hull)
        if not self.uses_opengl:
            self.view.high_contrast = self.high_contrast
        self.view.setMinimumSize(320, 260)
        layout.addWidget(self.view, 1)
        layout.addWidget(self.caption)
        self.caption.setVisible(False)
        self._fit_camera()
        self.set_angles(np.zeros(20))

    def _fit_camera(self) -> None:
        w, h = self.view.width(), self.view.height()
        # The projected fallback scales to the shorter side as it paints: only OpenGL's camera needs the aspect.
        centre, distance = camera_for(self.hand, h / w if self.uses_opengl and w > 0 and h > 0 else 1.0)
        if self.uses_opengl:
            from pyqtgraph import Vector

            self.gl.setCameraPosition(pos=Vector(*centre), distance=distance, elevation=CAMERA_ELEVATION_DEG,
                                      azimuth=camera_azimuth_deg(self.hand))
        else:
            self.view.set_azimuth(camera_azimuth_deg(self.hand))
            self.view.centre = centre
            self.view.extent_mm = 2.0 * distance * np.tan(np.radians(CAMERA_FOV_DEG) / 2.0)

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        if self.uses_opengl:  # the projected view scales to its own size as it paints
            self._fit_camera()

    def set_hand(self, hand: Hand) -> None:
        """Draw ``hand`` from now on (a patient's own size and the side measured), the camera fitted to it."""
        self.hand = hand
        if self.uses_opengl:
            self._skin.set_mesh(HandMesh(hand, self.high_contrast))
            self._hull.set_mesh(self._skin.mesh)
        self._fit_camera()
        if self._last is not None:
            self.set_angles(self._last, force=True)

    def set_high_contrast(self, on: bool) -> None:
        """Draw the hand in the high-contrast look (``on``) or the normal one (:mod:`app.widgets.hand3d`)."""
        on = bool(on)
        if on == self.high_contrast:
            return
        self.high_contrast = on
        if self.uses_opengl:
            self.gl.setBackgroundColor(HC_BACKGROUND_RGB if on else BACKGROUND_RGB)
            self._skin.set_high_contrast(on)
            self._skin.set_mesh(HandMesh(self.hand, on))  # its colours: pale grey and white, or skin
            self._hull.set_mesh(self._skin.mesh)
            if on:
                self.gl.addItem(self._hull)
            else:
                self.gl.removeItem(self._hull)
        else:
            self.view.high_contrast = on
        if self._last is not None:
            self.set_angles(self._last, force=True)
        self.view.update()

    def background_rgb(self) -> tuple[int, int, int]:
        """The background drawn behind the hand (0-255 each)."""
        return HC_BACKGROUND_RGB if self.high_contrast else BACKGROUND_RGB

    def set_angles(self, angles_rad: np.ndarray, force: bool = False) -> None:
        """Draw posture ``angles_rad`` (20,) rad; skipped when it has not changed."""
        a = np.asarray(angles_rad, dtype=float)
        if not np.all(np.isfinite(a)):
            return
        if not force and self._last is not None and np.array_equal(a, self._last):
            return
        self._last = a.copy()
        if not self.uses_opengl:
            self.view.set_lines(*hand_lines(self.hand, a))
            return
        self._skin.pose(a)
        if self.high_contrast:
            self._hull.posed()

    def grab_image(self):
        """What the view shows, as a QImage (the GL framebuffer where OpenGL draws it)."""
        return self.gl.grabFramebuffer() if self.uses_opengl else self.view.grab().toImage()

    def set_caption(self, text: str) -> None:
        if text != self.caption.text():
            self.caption.setText(text)
            self.caption.setVisible(bool(text))
