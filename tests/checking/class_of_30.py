"""A class of 30 answer files with planted mistakes, and the gradebook a teacher expects.

Each student answers the same eight results of the seed's exercises 9 (cone) and 10 (PRR
arm). Ten are right; the others carry one planted mistake each (some shared, as in a real
class): the source document's dropped m₁ (and a τ₁ consistent with it), a wrong z_C carried
into Steiner, a sign-flipped G, sine and cosine swapped, a duplicated key, a broken YAML
line, an unknown item, LaTeX answers, a transposed C, the tensor at the centre of mass
where frame {1} was asked, a mass in kg where grams were asked, and a file whose answers
are not a mapping. ``EXPECTED`` is the gradebook worked out by hand from the rules of
docs/answers.md (term credit: max(0, right − ½ extra) / key terms).
"""

from __future__ import annotations

from pathlib import Path

RIGHT = {
    ("u05-e09", "center_of_mass.3"): "h/4",
    ("u05-e09", "inertia_com.1.1"): "3*m*(h**2 + 4*R**2)/80",
    ("u05-e09", "inertia.1.1.1"): "m*(2*h**2 + 3*R**2)/20",
    ("u05-e09", "numeric.mass"): "2827.43 g",
    ("u05-e10", "M.1.1"): "m1 + m2 + m3",
    ("u05-e10", "tau.1"): "(m1 + m2 + m3)*d1_ddot - m3*(L3 + l3)*(theta2_ddot*sin(theta2)"
                          " + theta2_dot**2*cos(theta2))",
    ("u05-e10", "G"): "[0, g*m3*(L3 + l3)*cos(theta2), 0]",
    ("u05-e10", "C"): "[[0, -theta2_dot*m3*(L3 + l3)*cos(theta2), 0],"
                      " [0, theta3_dot*(Ix3 - Iy3)*cos(theta3)*sin(theta3), theta2_dot*(Ix3 - Iy3)*cos(theta3)*sin(theta3)],"
                      " [0, theta2_dot*(Iy3 - Ix3)*cos(theta3)*sin(theta3), 0]]",
}
LATEX = {
    ("u05-e09", "center_of_mass.3"): r"\frac{h}{4}",
    ("u05-e09", "inertia_com.1.1"): r"\frac{3}{80} m \left(h^{2} + 4 R^{2}\right)",
    ("u05-e09", "inertia.1.1.1"): r"\frac{m (2h^2 + 3R^2)}{20}",
    ("u05-e09", "numeric.mass"): "2827.4 g",
    ("u05-e10", "M.1.1"): r"m_1 + m_2 + m_3",
    ("u05-e10", "tau.1"): r"(m_1 + m_2 + m_3) \ddot{d}_1 - m_3 (L_3 + l_3) (\ddot{\theta}_2 \sin\theta_2"
                          r" + \dot{\theta}_2^2 \cos\theta_2)",
    ("u05-e10", "G"): r"\begin{pmatrix} 0 \\ g m_3 (L_3 + l_3) \cos\theta_2 \\ 0 \end{pmatrix}",
    ("u05-e10", "C"): RIGHT[("u05-e10", "C")],
}
ITEMS = list(RIGHT)


def _planted(n: int) -> dict:
    """Student n's answers: the right ones with the planted mistake of that student."""
    answers = dict(RIGHT)
    if 11 <= n <= 16:       # the source document's mistake: m₁ dropped, τ₁ consistent with it
        answers[("u05-e10", "M.1.1")] = "m2 + m3"
        answers[("u05-e10", "tau.1")] = ("(m2 + m3)*d1_ddot - m3*(L3 + l3)*(theta2_ddot*sin(theta2)"
                                         " + theta2_dot**2*cos(theta2))")
    elif 17 <= n <= 19:     # z_C = h/3, Steiner applied right with it
        answers[("u05-e09", "center_of_mass.3")] = "h/3"
        answers[("u05-e09", "inertia.1.1.1")] = "3*m*(h**2 + 4*R**2)/80 + m*h**2/9"
    elif n in (20, 21):     # G with its sign flipped
        answers[("u05-e10", "G")] = "[0, -g*m3*(L3 + l3)*cos(theta2), 0]"
    elif n == 22:           # sine and cosine swapped in τ₁
        answers[("u05-e10", "tau.1")] = ("(m1 + m2 + m3)*d1_ddot - m3*(L3 + l3)*(theta2_ddot*cos(theta2)"
                                         " + theta2_dot**2*sin(theta2))")
    elif n == 26:
        answers = dict(LATEX)
    elif n == 27:           # C transposed
        answers[("u05-e10", "C")] = RIGHT[("u05-e10", "C")] + "^T"
    elif n == 28:           # the tensor at the centre of mass where frame {1} was asked
        answers[("u05-e09", "inertia.1.1.1")] = "3*m*(h**2 + 4*R**2)/80"
    elif n == 29:           # kilograms written where the exercise's unit is grams
        answers[("u05-e09", "numeric.mass")] = "2.82743"
    return answers


def _yaml(student: str, answers: dict, extra: dict | None = None) -> str:
    lines = [f"student: {{id: {student}, name: \"Student {student}\"}}", "answers:"]
    for exercise in ("u05-e09", "u05-e10"):
        lines.append(f"  {exercise}:")
        for (ex, item), text in answers.items():
            if ex == exercise:
                quoted = text.replace("'", "''")
                lines.append(f"    {item}: '{quoted}'")
        for line in (extra or {}).get(exercise, []):
            lines.append(line)
    return "\n".join(lines) + "\n"


def write_class(folder: Path) -> list[Path]:
    """The 30 answer files, S01.yaml ... S30.yaml."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for n in range(1, 31):
        student = f"S{n:02d}"
        answers = _planted(n)
        if n == 23:         # a first attempt and a correction of τ₁: the key written twice
            text = _yaml(student, answers, {"u05-e10": ["    tau.1: 'm1*d1_ddot'"]})
        elif n == 24:       # a broken line: G's quote opens with " and closes with '
            text = _yaml(student, answers).replace("    G: '[0,", '    G: "[0,')
        elif n == 25:       # a result the exercise does not have
            text = _yaml(student, answers, {"u05-e10": ["    tau.9: '0'"]})
        elif n == 30:       # answers written as a list: nothing can be graded
            text = f"student: {{id: {student}, name: \"Student {student}\"}}\nanswers:\n  - tau.1: m1\n"
        else:
            text = _yaml(student, answers)
        path = folder / f"{student}.yaml"
        path.write_text(text, encoding="utf-8")
        paths.append(path)
    return paths


# (student, exercise, item) -> (verdict, score, max_score) for every row that is not right;
# every other answer of the 30 files is correct, 1 of 1.
EXPECTED_WRONG = {
    **{(f"S{n}", "u05-e10", "M.1.1"): ("partial", 0.6667, 1) for n in range(11, 17)},     # 2 of 3 terms
    **{(f"S{n}", "u05-e10", "tau.1"): ("follow_through", 1, 1) for n in range(11, 17)},  # = their M q'' + C q' + G
    **{(f"S{n}", "u05-e09", "center_of_mass.3"): ("incorrect", 0, 1) for n in range(17, 20)},
    **{(f"S{n}", "u05-e09", "inertia.1.1.1"): ("follow_through", 1, 1) for n in range(17, 20)},
    ("S20", "u05-e10", "G"): ("incorrect", 0, 1),          # one considered entry, its one term of the wrong sign
    ("S21", "u05-e10", "G"): ("incorrect", 0, 1),
    ("S22", "u05-e10", "tau.1"): ("partial", 0.1429, 1),   # 3 of 7 terms right, 4 extra: (3 - 2)/7
    ("S23", "u05-e10", "tau.1"): ("invalid", 0, 1),        # answered twice: neither attempt graded
    ("S24", "u05-e10", "G"): ("invalid", 0, 1),            # its line is not YAML
    ("S25", "u05-e10", "tau.9"): ("invalid", 0, 0),        # no such result
    ("S27", "u05-e10", "C"): ("partial", 0.2, 1),          # 5 considered entries, C₂₂ right
    ("S28", "u05-e09", "inertia.1.1.1"): ("partial", 0.25, 1),   # 3mR²/20 right, 3mh²/80 extra: (1 - 1/2)/2
    ("S29", "u05-e09", "numeric.mass"): ("incorrect", 0, 1),     # kilograms for grams
    ("S30", "", ""): ("invalid", 0, 0),                   # nothing readable: one row all the same
}
# the errors a teacher is told about, as (file name, line)
EXPECTED_ERRORS = {("S23.yaml", 13), ("S24.yaml", 11), ("S25.yaml", 13), ("S30.yaml", 2)}


def expected_gradebook() -> list[tuple[str, str, str, str, str, str]]:
    """Every row of the gradebook, in file order: (id, exercise, item, verdict, score, max)."""
    rows = []
    for n in range(1, 31):
        student = f"S{n:02d}"
        if n == 30:
            items = [("", "")]
        else:
            items = list(_planted(n))
            if n == 25:
                items.append(("u05-e10", "tau.9"))
        for exercise, item in items:
            verdict, score, top = EXPECTED_WRONG.get((student, exercise, item), ("correct", 1, 1))
            rows.append((student, exercise, item, verdict, f"{score:g}", f"{top:g}"))
    return rows
