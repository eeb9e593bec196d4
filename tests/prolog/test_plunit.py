"""Runs the Prolog rules' own plunit suites, one pytest case per ``prolog/*.plt``.

For ``prolog/foo.plt`` SWI-Prolog (run in ``prolog/``, so relative module loads work)
consults the sibling module ``foo.pl``, loads ``foo.plt`` and runs its tests. The case
fails, with swipl's output, when a test fails, when no test ran, or when loading
printed any warning or error (SWI-Prolog carries on after those, so they are counted
with a message hook). Modules without a ``.plt`` must at least load cleanly.

In SWI-Prolog 9.0.4 ``run_tests/0`` fails when a test failed, raised, failed an
assertion or succeeded with a wrong answer; the runner maps that to exit status 1.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from homekb.paths import PROLOG_DIR

TIMEOUT_S = 600

# Fixed Prolog text: the file names come in as data (argv after "--"), never as source.
_RUNNER = r"""
homekb_issue(Kind) :- memberchk(Kind, [warning, error]).
:- multifile user:message_hook/3.
:- dynamic user:message_hook/3.
user:message_hook(_, Kind, _) :- homekb_issue(Kind), flag(homekb_load_issues, N, N+1), fail.

homekb_main :-
    current_prolog_flag(argv, Argv),
    append(_, ['homekb-plunit', Module|Tests], Argv), !,
    consult(Module),
    forall(member(T, Tests), load_files(T, [if(changed), imports([])])),
    flag(homekb_load_issues, Issues, Issues),
    (   Issues > 0
    ->  format(user_error, "homekb: ~d warning(s) or error(s) while loading ~w~n", [Issues, [Module|Tests]]),
        halt(3)
    ;   true
    ),
    (   Tests == []
    ->  halt(0)
    ;   run_tests
    ->  aggregate_all(count, plunit:passed(_, _, _, _, _), Passed),
        (   Passed > 0
        ->  halt(0)
        ;   format(user_error, "homekb: no plunit test passed or ran in ~w~n", [Tests]),
            halt(4)
        )
    ;   halt(1)
    ).
"""


def _swipl() -> str:
    exe = shutil.which("swipl")
    if exe is None:
        pytest.fail("swipl not found: run scripts/setup.sh", pytrace=False)
    return exe


def run_prolog(module: Path, tests: list[Path], tmp_path: Path) -> subprocess.CompletedProcess:
    """Consult ``module``, load the ``tests`` files, run them; swipl's exit status says how it went."""
    runner = tmp_path / "homekb_plunit_runner.pl"
    runner.write_text(_RUNNER)
    cmd = [
        _swipl(),
        "--no-packs",
        "--no-tty",
        # Options go before the script: swipl passes anything after it on as arguments.
        "-g",
        "homekb_main",
        "-t",
        "halt(5)",
        str(runner),
        "--",
        "homekb-plunit",
        module.name,
        *[t.name for t in tests],
    ]
    return subprocess.run(
        cmd,
        cwd=module.parent,
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=TIMEOUT_S,
    )


_REASONS = {
    1: "plunit tests failed",
    3: "warnings or errors while loading",
    4: "no plunit test ran",
}


def _check(proc: subprocess.CompletedProcess, what: str) -> None:
    if proc.returncode != 0:
        reason = _REASONS.get(proc.returncode, f"swipl exited with status {proc.returncode}")
        pytest.fail(
            f"{what}: {reason}\n--- swipl stdout ---\n{proc.stdout}\n--- swipl stderr ---\n{proc.stderr}",
            pytrace=False,
        )


PLT_FILES = sorted(PROLOG_DIR.glob("*.plt"))
LONE_MODULES = sorted(p for p in PROLOG_DIR.glob("*.pl") if not p.with_suffix(".plt").exists())


def test_swipl_is_installed():
    _swipl()


@pytest.mark.parametrize("plt", PLT_FILES, ids=[p.name for p in PLT_FILES])
def test_plunit_suite(plt: Path, tmp_path: Path):
    module = plt.with_suffix(".pl")
    assert module.is_file(), f"{plt.name} has no sibling module {module.name}"
    _check(run_prolog(module, [plt], tmp_path), plt.name)


@pytest.mark.parametrize("module", LONE_MODULES, ids=[p.name for p in LONE_MODULES])
def test_module_without_plt_loads_cleanly(module: Path, tmp_path: Path):
    _check(run_prolog(module, [], tmp_path), module.name)
