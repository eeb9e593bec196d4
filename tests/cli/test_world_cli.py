"""homekb world check|new|show, run as a user would."""

from __future__ import annotations

from conftest import run_homekb


def test_new_writes_a_skeleton_that_checks_and_shows(tmp_path):
    out = run_homekb("world", "new", data_dir=tmp_path / "data")
    assert out.returncode == 0 and out.stdout.startswith("# A homekb world file")
    path = tmp_path / "mine.yaml"
    assert run_homekb("world", "new", str(path), data_dir=tmp_path / "data").returncode == 0
    assert run_homekb("world", "new", str(path), data_dir=tmp_path / "data").returncode == 1  # no overwrite
    checked = run_homekb("world", "check", str(path), data_dir=tmp_path / "data")
    assert checked.returncode == 0, checked.stderr
    assert "is fine" in checked.stdout and "floor plan generated" in checked.stdout
    shown = run_homekb("world", "show", str(path), data_dir=tmp_path / "data")
    assert shown.returncode == 0, shown.stderr
    text = shown.stdout
    assert "hallway" in text and "home:Hallway ⊑" in text
    assert "trash can" in text and "(also: bin)" in text
    # the apple is a fruit, whose defaults the skeleton replaces with the counter
    apple = next(line for line in text.splitlines() if line.strip().startswith("apple"))
    assert apple.split(None, 1)[1] == "usually: the counter"
    assert not (tmp_path / "data").exists()  # show used a scratch KB, not the data directory


def test_check_lists_every_problem_with_line_and_column(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text(
        "version: 2\n"
        "world: broken\n"
        "classes:\n"
        "  - {name: Lamp, parent: Lightning}\n"
        "categories:\n"
        "  - {name: decor, members: [Lamp, Vase]}\n"
        "rooms:\n"
        "  - {id: den, class: Study}\n")
    out = run_homekb("world", "check", str(path), data_dir=tmp_path / "data")
    assert out.returncode == 2
    lines = out.stderr.splitlines()
    text = path.read_text().splitlines()

    def col(line: int, word: str) -> int:  # 1-based, as editors count
        return text[line - 1].index(word) + 1

    assert lines[0] == f"{path}:4:{col(4, 'parent')}: classes[0].parent: unknown class 'Lightning' " \
                       "(did you mean 'Lighting'?)" or lines[0].startswith(
        f"{path}:4:{col(4, 'parent')}: classes[0].parent: unknown class 'Lightning'")
    assert lines[1] == f"{path}:6:{col(6, 'Vase')}: categories[0].members[1]: category 'Decor' names no class 'Vase'"
    assert lines[2] == f"{path}:8:{col(8, 'class')}: rooms[0].class: unknown class 'Study'"
    assert lines[-1] == f"3 problems in {path}"


def test_show_reports_a_category_that_makes_the_kb_inconsistent(tmp_path):
    # cutlery is no food vessel: a category under FoodVessel with a fork in it breaks
    # the disjointness the reasoner keeps, which only a KB can tell
    path = tmp_path / "cutlery.yaml"
    path.write_text(
        "version: 2\n"
        "world: cutlery\n"
        "categories:\n"
        "  - {name: crockery, parent: FoodVessel, members: [Plate, Fork]}\n"
        "rooms:\n"
        "  - {id: kitchen, class: Kitchen}\n"
        "furniture:\n"
        "  - {id: drawer, class: KitchenCabinet, room: kitchen}\n"
        "objects:\n"
        "  - {id: fork, class: Fork, in: drawer}\n")
    assert run_homekb("world", "check", str(path), data_dir=tmp_path / "data").returncode == 0
    shown = run_homekb("world", "show", str(path), data_dir=tmp_path / "data")
    assert shown.returncode == 1
    report = shown.stdout.split("Consistency:", 1)[1]
    assert "violation(s)" in report and "[unsatisfiable_class] class fork can have no instances" in report
