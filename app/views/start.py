"""Start: choose or create a patient, choose and connect the glove, with the link state always in view."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QSize, Qt, Signal
from PySide6.QtWidgets import (
    QButtonGroup,
    QComboBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QListWidget,
    QListWidgetItem,
    QPushButton,
    QRadioButton,
    QVBoxLayout,
    QWidget,
)

from app import data
from app import settings as keys
from app.background import run_in_background
from app.context import AppContext
from app.engine import EngineConfig, StatusSnapshot
from app.i18n import message as translated
from app.i18n import number
from app.style import look_notifier, text_scale_percent
from app.widgets.hand_choice import HandChoice
from app.widgets.link_badge import LinkBadge
from app.widgets.todays_plan import TodaysPlan
from app.widgets.weekly_goal import WeeklyGoal
from assessment.storage import HAND_LENGTH_RANGE_MM, check_hand_length_mm


def glove_ports() -> tuple[list[str], list[tuple[str, str]]]:
    """(ports that look like the glove, every serial port as (device, description))."""
    from glove.sources import discovery

    ports = discovery.comports()
    unnamed = QCoreApplication.translate("StartView", "serial port")
    every = [(p.device, f"{p.device} — {p.description or p.product or unnamed}") for p in ports]
    return discovery.find_glove_ports(), every


HAND_ROLE = Qt.ItemDataRole.UserRole + 1  # a patient item's hand length in mm (None: not measured)


def parse_hand_length(text: str) -> float | None:
    """The hand length typed (mm), None when left empty; ``ValueError`` with a message for the patient."""
    text = text.strip().replace(",", ".").removesuffix("mm").strip()
    if not text:
        return None
    lo, hi = HAND_LENGTH_RANGE_MM
    try:
        value = float(text)
    except ValueError:
        raise ValueError(QCoreApplication.translate(
            "StartView", "The hand length must be a number of millimetres, for example 180, or left empty.")) from None
    try:
        return check_hand_length_mm(value)
    except ValueError:
        raise ValueError(QCoreApplication.translate(
            "StartView", "A hand length of {value} mm cannot be right: it is usually between {lo} and {hi} mm, "
            "from the crease of the wrist to the tip of the middle finger. Measure again, or leave it empty.").format(
                value=f"{value:g}", lo=f"{lo:.0f}", hi=f"{hi:.0f}")) from None


class _FittingLayout(QVBoxLayout):
    """The page's layout, whose height for a width is its *least* height for it: each wrapped label the lines
    its text needs there, every other part its minimum height. The window's scroll area sizes the page by it;
    the usual height for width (every part's preferred height: the patient list's ten rows) scrolled the page
    at 1280 x 800."""

    _inside = False  # Qt's least height for width asks for the height for width first: that one is Qt's own

    def heightForWidth(self, width: int) -> int:
        if self._inside:
            return super().heightForWidth(width)
        self._inside = True
        try:
            return super().minimumHeightForWidth(width)
        finally:
            self._inside = False


class _TwoLineLabel(QLabel):
    """A wrapped label at least two lines of its font high, whatever font the style sheet gives it later (the
    patient's size): a grid does not ask a wrapped label for its height at the width it gives it. A minimum
    height taken from the font at construction was the 13 pt font's, before the page's 18 pt."""

    def minimumSizeHint(self) -> QSize:
        hint = super().minimumSizeHint()
        return QSize(hint.width(), max(hint.height(), 2 * self.fontMetrics().lineSpacing() + 4))

    def sizeHint(self) -> QSize:
        hint = super().sizeHint()
        return QSize(hint.width(), max(hint.height(), self.minimumSizeHint().height()))


GOAL_PT = 16  # the weekly goal beside the Start button at 100 % text (app.widgets.weekly_goal's size)
GOAL_ROW_FROM = 150  # text scale (%) from which the goal has a row of its own above the buttons


class StartView(QWidget):
    """Patient and glove. Emits :attr:`go_session` when the user asks to start exercising."""

    go_session = Signal()
    go_calibration = Signal()
    title = "Start"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.title = self.tr("Start")
        self.ctx = ctx
        self.setObjectName("patient")

        # --- patient ---
        self.patients = QListWidget()
        self.patients.setAccessibleName(self.tr("patients"))
        self.patients.currentItemChanged.connect(self._patient_chosen)
        self.new_name = QLineEdit()
        self.new_name.setPlaceholderText(self.tr("New patient's name"))
        self.new_name.setAccessibleName(self.tr("new patient name"))
        self.add_button = QPushButton(self.tr("&Add patient"))
        self.add_button.clicked.connect(self._add_patient)
        self.new_name.returnPressed.connect(self._add_patient)
        self.hand_length = QLineEdit()
        self.hand_length.setPlaceholderText(self.tr("e.g. 180"))
        self.hand_length.setAccessibleName(self.tr("new patient's hand length in millimetres"))
        self.hand_length.setToolTip(self.tr("From the crease of the wrist to the tip of the middle finger. "
                                    "Leave empty if not measured: an average hand is used."))
        self.hand_length.returnPressed.connect(self._add_patient)
        hand_label = QLabel(self.tr("&Hand length in mm (optional):"))
        hand_label.setBuddy(self.hand_length)
        hand_label.setWordWrap(True)  # never widens the patient column at the glove's expense
        self.patient_message = QLabel("")
        self.patient_message.setWordWrap(True)
        pbox = QGroupBox(self.tr("1. Who is exercising?"))
        pl = QVBoxLayout(pbox)
        pl.addWidget(self.patients, 1)
        pl.addWidget(QLabel(self.tr("New patient:")))
        pl.addWidget(self.new_name)  # its own row: a name has room, and so has the placeholder
        pl.addWidget(hand_label)
        pl.addWidget(self.hand_length)  # its own row too, its placeholder whole
        row = QHBoxLayout()
        row.addStretch(1)
        row.addWidget(self.add_button)
        pl.addLayout(row)
        pl.addWidget(self.patient_message)
        self.hand_choice = HandChoice()  # 3. the affected side and today's hand, under the glove

        # --- glove ---
        gbox = QGroupBox(self.tr("2. Which glove?"))
        gl = QGridLayout(gbox)
        self.kind_auto = QRadioButton(self.tr("Find my glove &automatically"))
        self.kind_port = QRadioButton(self.tr("Glove on &port:"))
        self.kind_sim = QRadioButton(self.tr("&Simulated glove (no glove needed)"))
        self.kinds = QButtonGroup(self)
        for i, b in enumerate((self.kind_auto, self.kind_port, self.kind_sim)):
            self.kinds.addButton(b, i)
        self.port_combo = QComboBox()
        self.port_combo.setAccessibleName(self.tr("serial port"))
        # A port's long description must not widen the page past the window; the list shows it whole.
        self.port_combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.port_combo.setMinimumContentsLength(10)
        self.refresh_button = QPushButton(self.tr("&Refresh ports"))
        self.refresh_button.clicked.connect(self.refresh_ports)
        self.sim_layout = QComboBox()
        self.sim_layout.addItem(self.tr("12 sensors (full)"), "full")
        self.sim_layout.addItem(self.tr("6 sensors (reduced)"), "reduced")
        self.sim_layout.setAccessibleName(self.tr("simulated glove layout"))
        self.detect_label = _TwoLineLabel("")
        self.detect_label.setWordWrap(True)
        gl.addWidget(self.kind_auto, 0, 0, 1, 3)
        gl.addWidget(self.kind_port, 1, 0)
        gl.addWidget(self.port_combo, 1, 1)
        gl.addWidget(self.refresh_button, 1, 2)
        gl.addWidget(self.kind_sim, 2, 0, 1, 3)  # the whole row: its label is never cut
        gl.addWidget(self.sim_layout, 3, 1, 1, 2, Qt.AlignmentFlag.AlignLeft)  # over two columns: never wider
        gl.addWidget(self.detect_label, 4, 0, 1, 3)
        self.connect_button = QPushButton(self.tr("&Connect the glove"))
        self.connect_button.clicked.connect(self.toggle_connection)
        self.badge = LinkBadge(named=False)  # in the glove's box, beside its Connect button
        self.glove_label = QLabel("")
        self.glove_label.setWordWrap(True)
        self.glove_label.setVisible(False)  # its row takes no height until there is something to say
        gl.addWidget(self.connect_button, 5, 0)
        gl.addWidget(self.badge, 5, 1, 1, 2)
        gl.addWidget(self.glove_label, 6, 0, 1, 3)
        gl.setColumnStretch(1, 1)
        gl.setVerticalSpacing(2)  # the rows are tall already (large fonts); the box must fit above the hand
        gl.setRowStretch(4, 1)  # spare height to the detection message, which wraps onto two lines
        margins = gl.contentsMargins()
        gl.setContentsMargins(margins.left(), 2, margins.right(), 2)
        for b in (self.kind_auto, self.kind_port, self.kind_sim):
            b.toggled.connect(self._glove_choice_changed)
        self.port_combo.currentIndexChanged.connect(self._glove_choice_changed)
        self.sim_layout.currentIndexChanged.connect(self._glove_choice_changed)

        # --- next steps ---
        self.calibrate_button = QPushButton(self.tr("Calibrate the glove…"))
        self.calibrate_button.clicked.connect(self.go_calibration)
        self.start_button = QPushButton(self.tr("Start exercising  ▶"))
        self.start_button.setObjectName("primary")
        self.start_button.clicked.connect(self.go_session)
        nav = QGridLayout()

        # Today's plan is one band at the top, the width of the page (a line per exercise); under it the
        # two columns: who, and which glove with the hand below it. At 1280 x 800 every line keeps its size.
        self.todays_plan = TodaysPlan(ctx)  # the home program: today's exercises, and its editor
        cols = QHBoxLayout()
        cols.addWidget(pbox, 2)
        right = QVBoxLayout()
        right.setSpacing(2)
        right.addWidget(gbox, 1)
        right.addWidget(self.hand_choice)
        cols.addLayout(right, 3)
        layout = _FittingLayout(self)
        layout.setContentsMargins(4, 2, 4, 2)  # the page's width is the window's: no margin to spare
        layout.setSpacing(2)
        layout.addWidget(self.todays_plan)
        layout.addLayout(cols, 1)
        # The next steps stay in sight under the page (the main window puts this footer below the view's
        # scroll area): a page taller than the window scrolls, its Start button does not. The weekly goal and
        # streak stand beside them, always in view. At 1280 x 800 with a home program the page then fits without
        # scrolling at 100 % text: the row of a heading ("Welcome to Glove Rehab", the nav names the page) and
        # the goal beside it, the boxes' margins and the spacing between them made it scroll by about 80 px.
        self.weekly_goal = WeeklyGoal(ctx)
        self.weekly_goal.goal_label.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter)
        self._footer_layout = nav
        self._place_goal(text_scale_percent(keys.read(ctx.settings, keys.UI_TEXT_SCALE)))
        look_notifier().changed.connect(self._look_changed)
        self.footer = QWidget()
        self.footer.setObjectName("patient")  # the patient's large text, as on the page above it
        self.footer.setLayout(nav)
        nav.setContentsMargins(4, 2, 4, 2)
        # The boxes' own margins, thin: their titles and rows are tall already at the patient's size.
        for box in (self.todays_plan, pbox, self.hand_choice):
            m = box.layout().contentsMargins()
            box.layout().setContentsMargins(m.left(), 1, m.right(), 2)
        self.todays_plan.layout().setVerticalSpacing(2)
        layout.addWidget(self.footer)  # taken out by the main window (app.main_window.scrolling)
        self.setTabOrder(self.patients, self.new_name)
        self.setTabOrder(self.new_name, self.hand_length)
        self.setTabOrder(self.hand_length, self.add_button)
        self.setTabOrder(self.add_button, self.kind_auto)
        # After the glove: the hand below it, then the home program and the next steps.
        chain = [self.connect_button, *self.hand_choice.affected_buttons.values(),
                 *self.hand_choice.exercise_buttons.values(), self.todays_plan.edit_button, self.calibrate_button,
                 self.start_button]
        for a, b in zip(chain, chain[1:]):
            self.setTabOrder(a, b)

        self.hand_choice.bind(ctx)
        ctx.engine.glove_ready.connect(self._glove_ready)
        ctx.engine.failed.connect(self._failed)
        ctx.engine.stopped.connect(lambda _reason: self._update_connect_button())
        ctx.engine.started.connect(self._update_connect_button)
        self._restore_choice()
        self.refresh_ports()
        self.reload_patients()
        self._update_start()

    # --- patients --------------------------------------------------------------------------------------

    def reload_patients(self, select: str | None = None) -> None:
        select = select or keys.read(self.ctx.settings, keys.PATIENT_LAST)
        run_in_background(lambda: data.list_patients(self.ctx.db_path), lambda rows: self._show_patients(rows, select),
                          self._patient_error, context=self)

    def _show_patients(self, rows: list[tuple[int, str]], select: str) -> None:
        self.patients.blockSignals(True)
        self.patients.clear()
        chosen = None
        for pid, name, hand_mm in rows:
            item = QListWidgetItem(name)
            item.setData(Qt.ItemDataRole.UserRole, pid)
            item.setData(HAND_ROLE, hand_mm)
            item.setToolTip(self.tr("Hand length {mm} mm").format(mm=number(hand_mm, 0)) if hand_mm is not None
                            else self.tr("Hand length not measured"))
            self.patients.addItem(item)
            if name == select:
                chosen = item
        self.patients.blockSignals(False)
        if not rows:
            self.patient_message.setText(self.tr("No patients yet: type a name and press Add patient."))
        else:
            self.patient_message.setText("")
        if chosen is not None:
            self.patients.setCurrentItem(chosen)

    def _patient_chosen(self, item: QListWidgetItem | None, _previous=None) -> None:
        if item is None:
            return
        hand_mm = item.data(HAND_ROLE)
        self.ctx.set_patient(int(item.data(Qt.ItemDataRole.UserRole)), item.text(),
                             None if hand_mm is None else float(hand_mm))
        self.patient_message.setText(
            self.tr("{name}: hand length {mm} mm.").format(name=item.text(), mm=number(float(hand_mm), 0))
            if hand_mm is not None else
            self.tr("{name}: hand length not measured; an average hand is used.").format(name=item.text()))
        self._update_start()

    def _add_patient(self) -> None:
        name = self.new_name.text().strip()
        if not name:
            self.patient_message.setText(self.tr("Type the new patient's name first."))
            return
        try:
            hand_mm = parse_hand_length(self.hand_length.text())
        except ValueError as exc:
            self.patient_message.setText(f"✖ {exc}")
            self.hand_length.setFocus()
            return
        self.add_button.setEnabled(False)

        def done(result):
            self.add_button.setEnabled(True)
            self.new_name.clear()
            self.hand_length.clear()
            self.patient_message.setText("✔ " + (
                self.tr("{name} was added, hand length {mm} mm.").format(name=result[1], mm=number(hand_mm, 0))
                if hand_mm is not None else self.tr("{name} was added.").format(name=result[1])))
            self.reload_patients(select=result[1])

        def failed(message):
            self.add_button.setEnabled(True)
            self.patient_message.setText(f"✖ {message}")

        run_in_background(lambda: data.add_patient(self.ctx.db_path, name, hand_mm), done, failed, context=self)

    def _patient_error(self, message: str) -> None:
        self.patient_message.setText("✖ " + self.tr("Cannot read the patients: {reason}").format(reason=message))

    # --- glove -----------------------------------------------------------------------------------------

    def _restore_choice(self) -> None:
        {"auto": self.kind_auto, "port": self.kind_port, "sim": self.kind_sim}[self.ctx.source_kind].setChecked(True)
        i = self.sim_layout.findData(self.ctx.sim_layout)
        self.sim_layout.setCurrentIndex(max(i, 0))

    def refresh_ports(self) -> None:
        try:
            gloves, ports = glove_ports()
        except Exception as exc:  # noqa: BLE001 - listing ports must never break the start view
            gloves, ports = [], []
            self.detect_label.setText(self.tr("Cannot list the serial ports: {reason}").format(reason=exc))
        self.port_combo.blockSignals(True)
        self.port_combo.clear()
        for device, text in ports:
            self.port_combo.addItem(text, device)
        i = self.port_combo.findData(self.ctx.port)
        if i >= 0:
            self.port_combo.setCurrentIndex(i)
        self.port_combo.blockSignals(False)
        self.kind_port.setEnabled(bool(ports))
        self.port_combo.setEnabled(bool(ports))
        if gloves:
            self.detect_label.setText("✔ " + self.tr("Glove found on {port}.").format(port=gloves[0]))
        elif ports:
            self.detect_label.setText(self.tr("No glove recognised among the serial ports; choose its port, "
                                      "or use the simulated glove."))
        else:
            self.detect_label.setText(self.tr("⚠ No glove found. Plug it in and press Refresh ports, "
                                      "or use the simulated glove."))
        if not gloves and self.ctx.source_kind != "port":
            self.kind_sim.setChecked(True)
        self._glove_choice_changed()

    def _look_changed(self, text_scale: int, _high_contrast: bool) -> None:
        self._place_goal(text_scale)

    def _place_goal(self, text_scale: int) -> None:
        """The weekly goal at the text size (``text_scale`` percent) beside the next steps, or from
        :data:`GOAL_ROW_FROM` on a row of its own above them (beside them it was squeezed to a word a line)."""
        nav = self._footer_layout
        for w in (self.weekly_goal, self.calibrate_button, self.start_button):
            nav.removeWidget(w)
        label = self.weekly_goal.goal_label
        label.setStyleSheet(f"font-size: {int(round(GOAL_PT * text_scale / 100.0))}pt;")
        own_row = text_scale >= GOAL_ROW_FROM
        nav.addWidget(self.weekly_goal, 0, 0, 1, 3 if own_row else 1)
        nav.addWidget(self.calibrate_button, 1 if own_row else 0, 1)
        nav.addWidget(self.start_button, 1 if own_row else 0, 2)
        nav.setColumnStretch(0, 1)

    def _glove_choice_changed(self, *_args) -> None:
        if self.kind_port.isChecked() and self.port_combo.count():
            self.ctx.set_source("port", str(self.port_combo.currentData()))
        elif self.kind_sim.isChecked():
            self.ctx.set_source("sim", sim_layout=str(self.sim_layout.currentData()))
        elif self.kind_auto.isChecked():
            self.ctx.set_source("auto")

    def toggle_connection(self) -> None:
        engine = self.ctx.engine
        if engine.running:
            engine.stop()
        else:
            self._say_glove(self.tr("Connecting…"))
            engine.start(EngineConfig(self.ctx.source_url(reps=40), hand=self.ctx.hand()))
        self._update_connect_button()

    def _update_connect_button(self) -> None:
        self.connect_button.setText(self.tr("&Disconnect") if self.ctx.engine.running
                                    else self.tr("&Connect the glove"))

    def _say_glove(self, text: str) -> None:
        self.glove_label.setText(text)
        self.glove_label.setVisible(bool(text))

    def _glove_ready(self, glove) -> None:
        layout = {"full": self.tr("full"), "reduced": self.tr("reduced")}.get(glove.layout, glove.layout)
        self._say_glove(self.tr("Glove {serial}: {n} sensors ({layout} layout), {rate} samples per second.").format(
            serial=glove.serial_number, n=glove.n_imus, layout=layout, rate=number(glove.rate_hz, 0)))

    def _failed(self, message: str) -> None:
        self._say_glove(f"✖ {translated(message)}")

    def _update_start(self) -> None:
        has = self.ctx.patient_id is not None
        self.start_button.setEnabled(has)
        self.start_button.setToolTip("" if has else self.tr("Choose or add a patient first"))

    # --- the frame timer -------------------------------------------------------------------------------

    def refresh(self, snap: StatusSnapshot) -> None:
        self.badge.show_status(snap)
