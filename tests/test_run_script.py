"""workflow/run_script.py: jobs see the `snakemake` object the script: directive gave them."""

import importlib.util
import json
import sys


def _runner(root):
    spec = importlib.util.spec_from_file_location("run_script", root / "workflow" / "run_script.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_files_by_position_and_by_name(root):
    rs = _runner(root)
    f = rs.Files(["a.json", "b.json", "c.json", "d.py"], {"one": [0, None], "many": [1, 3]})
    assert f[0] == "a.json" and f[-1] == "d.py" and list(f) == ["a.json", "b.json", "c.json",
                                                                  "d.py"]  # fmt: skip
    assert f.one == "a.json" and f["one"] == "a.json"  # a named single file: a string
    assert f.many == ["b.json", "c.json"] and f["many"] == f.many  # a named group: a list
    v = rs.Values({"cfg": {"N": 3}, "area": "lqg"})
    assert v.cfg == {"N": 3} and v["area"] == "lqg"


def test_a_script_runs_with_its_job(root, tmp_path):
    rs = _runner(root)
    script = tmp_path / "job.py"
    out = tmp_path / "out.json"
    script.write_text(
        "import json\n"
        "sm = snakemake  # noqa: F821\n"
        "json.dump({'log': sm.log[0], 'x': sm.params.x, 'w': sm.wildcards.plant,"
        " 'named': sm.input.models, 'main': __name__}, open(sm.output[0], 'w'))\n"
    )
    values = json.dumps({"params": {"x": [1, 2]}, "wildcards": {"plant": "p1"}})
    files = json.dumps({"input": {"files": ["m1", "m2"], "names": {"models": [0, 2]}},
                        "output": {"files": [str(out)], "names": {}}})  # fmt: skip
    rs.main([str(script), "results/logs/x.log", values, files])
    got = json.loads(out.read_text())
    assert got == {"log": "results/logs/x.log", "x": [1, 2], "w": "p1", "named": ["m1", "m2"],
                   "main": "__main__"}  # fmt: skip


def test_the_runner_imports_no_snakemake(root):
    import subprocess

    code = (f"import runpy, sys; runpy.run_path({str(root / 'workflow' / 'run_script.py')!r});"
            "print('snakemake' in sys.modules)")  # fmt: skip
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)  # fmt: skip
    assert out.stdout.strip() == "False"  # its start-up is what the runner saves per job
