"""The Python module against the command line on the shipped scenes, its
errors (Python exceptions, nothing on stderr, the interpreter alive), and
solves from several Python threads."""
import json
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import isolux

SOURCE = os.environ["ISOLUX_SOURCE_DIR"]
EXECUTABLE = os.environ["ISOLUX_EXECUTABLE"]
BOX = os.path.join(SOURCE, "data", "scenes", "occluded_box.json")


def floor_points():
    x, y = np.meshgrid(np.linspace(-1.9, 1.9, 12), np.linspace(-1.9, 1.9, 12))
    points = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    return points, np.tile([0.0, 0.0, 1.0], (len(points), 1))


def run(*args, cwd):
    return subprocess.run([EXECUTABLE, *args], cwd=cwd, capture_output=True, text=True)


def write_points(path, points, normals):
    with open(path, "w") as f:
        f.write("x,y,z,nx,ny,nz\n")
        for p, n in zip(points, normals):
            f.write(",".join(repr(float(v)) for v in (*p, *n)) + "\n")


def read_e(path):
    rows = np.genfromtxt(path, delimiter=",", names=True)
    return np.asarray(rows["E"], dtype=float)


@pytest.mark.parametrize("unoccluded", [False, True])
def test_irradiance_is_the_commands_bit_for_bit(tmp_path, unoccluded):
    scene = isolux.Scene.read(BOX)
    points, normals = floor_points()
    values = isolux.irradiance(scene, points, normals, unoccluded=unoccluded)
    assert values.shape == (len(points),) and values.dtype == np.float64
    write_points(tmp_path / "p.csv", points, normals)
    args = ["irradiance", BOX, "--points", "p.csv", "--out", "e.csv"]
    r = run(*(args + (["--unoccluded"] if unoccluded else [])), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert np.array_equal(values, read_e(tmp_path / "e.csv"))


def test_irradiance_with_a_luminaire_is_the_commands(tmp_path):
    # A type C table with upward light behind a plate that shadows part of it.
    (tmp_path / "panel.ies").write_text(
        "IESNA:LM-63-2002\n[TEST] isolux python test\nTILT=NONE\n"
        "1 -1 1 5 3 1 2 0.3 0.6 0\n1 1 40\n0 45 90 135 180\n0 90 180\n"
        "1000 800 300 100 50\n1000 700 200 80 50\n1000 600 150 60 50\n")
    (tmp_path / "scene.json").write_text(
        '{"isolux": 2, "units": "photometric", "surfaces": ['
        '{"name": "floor", "vertices": [[-3,-3,0],[3,-3,0],[3,3,0],[-3,3,0]]},'
        '{"name": "plate", "vertices": [[-1,-1,1.5],[0.1,-1,1.5],[0.1,1,1.5],[-1,1,1.5]]}],'
        '"luminaires": [{"name": "L1", "photometry": "panel.ies", "position": [0, 0, 2]}]}')
    scene = isolux.Scene.read(str(tmp_path / "scene.json"))
    points = np.array([[-1.5 + 0.5 * i, 0.2, 0.0] for i in range(7)])
    normals = np.tile([0.0, 0.0, 1.0], (len(points), 1))
    values = isolux.irradiance(scene, points, normals, tolerance=0.002, floor=0.0)
    write_points(tmp_path / "p.csv", points, normals)
    r = run("irradiance", "scene.json", "--points", "p.csv", "--out", "e.csv",
            "--tolerance", "0.002", "--floor", "0", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert np.array_equal(values, read_e(tmp_path / "e.csv"))
    assert values[3] < isolux.irradiance(scene, points, normals, unoccluded=True)[3]


def test_cylindrical_irradiance_is_the_commands(tmp_path):
    scene = isolux.Scene.read(BOX)
    points, _ = floor_points()
    points = points + [0.0, 0.0, 1.2]
    axes = np.tile([0.0, 0.0, 1.0], (len(points), 1))
    values, errors = isolux.cylindrical_irradiance(scene, points, axes)
    write_points(tmp_path / "p.csv", points, axes)
    r = run("irradiance", BOX, "--points", "p.csv", "--out", "e.csv", "--cylindrical",
            cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = np.genfromtxt(tmp_path / "e.csv", delimiter=",", names=True)
    assert np.array_equal(values, rows["E"])
    assert np.array_equal(errors, rows["E_estimated_error"])
    assert (values > 0).all() and (errors <= 1e-4 * values).all()


def test_semi_cylindrical_irradiance_is_the_commands(tmp_path):
    scene = isolux.Scene.read(BOX)
    points, _ = floor_points()
    points = points + [0.0, 0.0, 1.2]
    axes = np.tile([0.0, 0.0, 1.0], (len(points), 1))
    values, errors = isolux.semi_cylindrical_irradiance(scene, points, axes, (1.0, 0.5, 0.0))
    write_points(tmp_path / "p.csv", points, axes)
    r = run("irradiance", BOX, "--points", "p.csv", "--out", "e.csv",
            "--semi-cylindrical", "1,0.5,0", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = np.genfromtxt(tmp_path / "e.csv", delimiter=",", names=True)
    assert np.array_equal(values, rows["E"])
    assert np.array_equal(errors, rows["E_estimated_error"])
    with pytest.raises(isolux.InputError, match="point 1: the axis is parallel"):
        isolux.semi_cylindrical_irradiance(scene, points, axes, (0.0, 0.0, 2.0))


def test_solve_writes_what_the_command_writes(tmp_path):
    scene = isolux.Scene.read(BOX)
    field = isolux.solve(scene, tolerance=0.1, threads=2)
    field.write(str(tmp_path / "py"))
    r = run("solve", BOX, "--out", "cli", "--tolerance", "0.1", "--threads", "2", "--quiet",
            cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "py" / "field.vtu").read_bytes() == (tmp_path / "cli" / "field.vtu").read_bytes()
    assert sorted(os.listdir(tmp_path / "py")) == sorted(os.listdir(tmp_path / "cli"))
    report = field.report
    written = json.loads((tmp_path / "py" / "report.json").read_text())
    assert report["totals"] == written["totals"]
    assert report["zones"] == written["zones"]
    # probe: as `isolux probe` on the command's file.
    points, normals = floor_points()
    write_points(tmp_path / "p.csv", points, normals)
    r = run("probe", "cli/field.vtu", "--points", "p.csv", "--out", "probed.csv", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert np.array_equal(field.probe(points, normals), read_e(tmp_path / "probed.csv"))


def test_isolux_levels_reach_the_written_lines(tmp_path):
    scene = isolux.Scene.read(BOX)
    isolux.solve(scene, tolerance=0.1, isolux_levels=[2.5, 5, 7.5]).write(str(tmp_path / "py"))
    r = run("solve", BOX, "--out", "cli", "--tolerance", "0.1", "--isolux-levels", "2.5,5,7.5",
            "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "py" / "isolux.vtp").read_bytes() == (tmp_path / "cli" / "isolux.vtp").read_bytes()
    with pytest.raises(isolux.UsageError, match="--isolux-levels"):
        isolux.solve(scene, isolux_levels=[5, 2])


def test_samples_bounds_and_mesh():
    field = isolux.solve(isolux.Scene.read(BOX), tolerance=0.1, interreflection=False)
    mesh = field.mesh()
    assert mesh["cell_offsets"][-1] == len(mesh["cell_nodes"])
    assert set(np.unique(mesh["region"])) <= {0, 1, 2}
    assert (mesh["region"] > 0).any()  # the box's shadow
    first = mesh["points"][mesh["cell_nodes"][mesh["cell_offsets"][:-1]]]
    values, bounds = field.sample(first)
    assert np.array_equal(values, field.probe(first))
    assert (bounds >= 0).all()
    floor_id = dict((name, i) for i, name in field.receivers)["floor"]
    floor = field.mesh(surface=floor_id)
    assert (floor["surface_id"] == floor_id).all()
    assert np.isnan(field.probe(np.array([[9.0, 9.0, 9.0]])))[0]


def test_polygons_make_the_file_scene():
    polygons = [
        {"name": "lamp", "vertices": [[-0.5, -0.5, 2.5], [-0.5, 0.5, 2.5], [0.5, 0.5, 2.5],
                                      [0.5, -0.5, 2.5]], "emission": 100},
        {"name": "floor", "vertices": [[-2, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0]],
         "reflectance": 0.5},
        {"name": "box top", "vertices": [[-0.3, -0.3, 0.8], [0.3, -0.3, 0.8], [0.3, 0.3, 0.8],
                                         [-0.3, 0.3, 0.8]], "reflectance": [0.3, 0.3, 0.3]},
    ]
    memory = isolux.Scene.from_polygons(polygons)
    points, normals = floor_points()
    assert np.array_equal(isolux.irradiance(memory, points, normals),
                          isolux.irradiance(isolux.Scene.read(BOX), points, normals))


def test_errors_are_exceptions_with_the_commands_messages(capfd):
    scene = isolux.Scene.read(BOX)
    with pytest.raises(isolux.UsageError, match=r"^solve: --tolerance: must be in \(0, 1\)"):
        isolux.solve(scene, tolerance=1.5)
    with pytest.raises(isolux.UsageError, match="--budget applies only to the uniform methods"):
        isolux.solve(scene, budget=16)
    with pytest.raises(isolux.InputError, match="^nope.json: cannot open"):
        isolux.Scene.read("nope.json")
    with pytest.raises(isolux.InputError, match="is not planar|not planar"):
        isolux.Scene.from_polygons([{"vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]],
                                     "emission": 1}])
    points, normals = floor_points()
    with pytest.raises(ValueError, match=r"points: expected an \(N, 3\) array"):
        isolux.irradiance(scene, points[:, :2], normals)
    with pytest.raises(isolux.InputError, match=r"normals\[0\]: is zero"):
        isolux.irradiance(scene, points[:1], np.zeros((1, 3)))
    with pytest.raises(isolux.InputError, match=r"points\[0\]: is not finite"):
        isolux.irradiance(scene, np.array([[np.nan, 0, 0]]), normals[:1])
    with pytest.raises(TypeError):
        isolux.solve(scene, no_such_option=1)
    assert issubclass(isolux.InputError, ValueError) and issubclass(isolux.UsageError, ValueError)
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    # The interpreter is alive and the module still works.
    assert isolux.irradiance(scene, points[:1], normals[:1]).shape == (1,)


def test_solves_from_threads_equal_solves_one_after_another():
    scene = isolux.Scene.read(BOX)
    points, _ = floor_points()
    alone = isolux.solve(scene, tolerance=0.2).probe(points)
    results = [None] * 3

    def work(k):
        results[k] = isolux.solve(scene, tolerance=0.2).probe(points)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r, alone)


def test_ctrl_c_interrupts_a_solve(tmp_path):
    # A child interpreter solves the office and sends itself SIGINT after
    # 1 s: a KeyboardInterrupt, well before the solve would end.
    office = os.path.join(SOURCE, "data", "scenes", "office", "office.json")
    code = f"""
import os, signal, threading, time, isolux
scene = isolux.Scene.read({office!r})
threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
start = time.monotonic()
try:
    isolux.solve(scene, tolerance=0.05)
    print("finished")
except KeyboardInterrupt:
    print("interrupted after %.2f s" % (time.monotonic() - start))
"""
    env = dict(os.environ)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("interrupted after"), r.stdout
    assert float(r.stdout.split()[2]) < 2.5, r.stdout
