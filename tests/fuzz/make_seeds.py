#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into tests/fuzz/corpus/<target>/.

Not run by CI: the seeds are committed. Rerun after a change of the file formats:
    python3 tests/fuzz/make_seeds.py build/headless/cocotte build/tests/fuzz/settings_seeds
(settings_seeds, built with the fuzz targets, writes settings files with the studio's writer.)
Real files (the step example, the head of arm-2016, models written by `cocotte learn`) and
hostile variants of them (every bad-input class the readers must refuse).
The model seeds named v1-*.json were written by a program of model format 1 (main at a31e9ff, one
"forest" per group), those named v2-*.json by a program of model format 2 (main at ea6de97,
OpenCV's sub-forests as text); both are kept as they are: this script does not write them, the
reader still takes those formats, and tests/core/test_opencv_forests.cpp predicts with them. The trace seed v1-step-8-points.json was written by a program of
trace version 1 (main at 3e27a2e) and is kept the same way.
"""
import json
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
STEP = ROOT / "assets" / "examples" / "step"
ARM = ROOT.parent / "shared" / "datasets" / "arm-2016"


def write(target, name, data):
    folder = HERE / "corpus" / target
    folder.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    (folder / name).write_bytes(data)


def head(text, lines):
    return "".join(text.splitlines(keepends=True)[:lines])


def csv_seeds(step_csv, arm_csv):
    write("csv", "step.csv", step_csv)
    write("csv", "arm-head.csv", arm_csv)
    small = "x, y, y_prec\n0.0125, 0.178884, 0.05\n0.0375, 0.168253, 0.05\n"
    write("csv", "bom-crlf.csv", "\ufeff" + small.replace("\n", "\r\n"))
    write("csv", "trailing-blank-lines.csv", small + "\n \n\n")
    write("csv", "spaces-and-signs.csv", "  a ,b,c\n +1, -2.5e-3 ,  .5\n1E10,-0,0x1\n")
    write("csv", "ragged.csv", small + "1, 2\n")
    write("csv", "nan-inf.csv", "a,b\nnan,1\ninf,-inf\n1e999,2\n")
    write("csv", "empty-field.csv", "a,b,c\n1,,3\n")
    write("csv", "duplicate-column.csv", "a,b,a\n1,2,3\n")
    write("csv", "empty-column-name.csv", "a,,c\n1,2,3\n")
    write("csv", "header-only.csv", "a,b,c\n")
    write("csv", "blank-inside.csv", "a,b\n1,2\n\n3,4\n")
    write("csv", "blank-before-header.csv", "\na,b\n1,2\n")
    write("csv", "binary.csv", b"a,b\n1,\x002\n\x7f\xff,3\n")
    write("csv", "not-a-number.csv", "a,b\n1,two\n1 2,3\n")
    write("csv", "long-number.csv", "a\n" + "9" * 400 + "." + "1" * 400 + "\n")
    write("csv", "empty.csv", "")
    write("csv", "quoted-fields.csv", 'x, "y", y_prec\n0.5, "1,5", 0.05\n')


def structure_seeds(step_structure, arm_structure):
    write("structure", "step.txt", step_structure)
    write("structure", "arm.txt", arm_structure)
    write("structure", "bom-crlf.txt", "\ufeff" + step_structure.replace("\n", "\r\n"))
    write("structure", "constant-precision.txt", "x\ny 0.05\nz 1e-3\n\ny z\n")
    write("structure", "two-groups.txt", "a\nb\nx x_prec\ny y_prec\n\nx\ny\n\n\n")
    write("structure", "no-group.txt", "x\ny y_prec\n")
    write("structure", "duplicate-name.txt", "x\nx\ny 1\n\ny\n")
    write("structure", "no-precision.txt", "x\ny\n\ny\n")
    write("structure", "bad-precision.txt", "x\ny 0\nz -1\nw nan\nv inf\nu 1e999\n\ny z w v u\n")
    write("structure", "two-output-groups.txt", "x\ny 1\n\ny\ny\n")
    write("structure", "undeclared-output.txt", "x\ny 1\n\nz\n")
    write("structure", "three-words.txt", "x\ny 1 2\n\ny\n")
    write("structure", "no-input.txt", "y 1\n\ny\n")
    write("structure", "binary.txt", b"x\ny \x01\n\ny\n")
    write("structure", "blank.txt", " \n\t\r\n")


def dataset_seeds(step_structure, step_csv, arm_structure, arm_csv):
    def pair(name, structure, csv):
        write("dataset", name, structure.encode() + b"\0" + csv.encode())

    pair("step", step_structure, step_csv)
    pair("arm-head", arm_structure, arm_csv)
    small = "x, y, y_prec\n0.0125, 0.178884, 0.05\n0.0375, 0.168253, 0.05\n"
    pair("constant-precision", "x\ny 0.05\n\ny\n", "x,y\n1,2\n3,4\n")
    pair("missing-input-column", "x\nw\ny y_prec\n\ny\n", small)
    pair("missing-output-column", "x\nz z_prec\n\nz\n", small)
    pair("missing-precision-column", "x\ny p\n\ny\n", small)
    pair("zero-precision-value", "x\ny y_prec\n\ny\n", "x,y,y_prec\n1,2,0\n")
    pair("negative-precision-value", "x\ny y_prec\n\ny\n", "x,y,y_prec\n1,2,0.1\n1,2,-1\n")
    pair("precision-is-an-input", "x\ny x\n\ny\n", small)
    pair("two-groups", "a\nx x_prec\ny y_prec\n\nx\ny\n", "a,x,x_prec,y,y_prec\n1,2,3,4,5\n")


def model_seeds(cocotte):
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)

        def learn(name, data, structure, *options):
            out = scratch / name
            subprocess.run([cocotte, "learn", "--data", data, "--structure", structure,
                            "-o", out, *options], check=True, stdout=subprocess.DEVNULL)
            text = out.read_text()
            write("model", name, text)
            return text

        step = (STEP / "data.csv", STEP / "structure.txt")
        arm = (ARM / "training.csv", ARM / "structure.txt")
        learn("step-one-skill.json", *step, "--points", "10", "--trees", "1")
        step_text = learn("step-1-tree.json", *step, "--trees", "1")
        learn("step-3-trees.json", *step, "--trees", "3")
        arm_text = learn("arm-100-points.json", *arm, "--points", "100", "--trees", "1")
        rule_text = learn("step-neighbour-rule.json", *step, "--trees", "3", "--neighbours", "3",
                          "--neighbour-margin", "0.3")
        # The default predicts with the neighbour rule; --paper's file has the forest alone.
        learn("step-paper.json", *step, "--trees", "3", "--paper")

    write("model", "truncated.json", step_text[: len(step_text) // 2])
    broken = json.loads(rule_text)
    broken["groups"][0]["neighbour_rule"]["explained_by"][0] = [123456]
    write("model", "neighbour-rule-unknown-skill.json", json.dumps(broken))
    model = json.loads(step_text)
    write("model", "version-4.json", json.dumps(dict(model, version=4)))
    write("model", "version-1-with-forests.json", json.dumps(dict(model, version=1)))
    write("model", "other-format.json", json.dumps(dict(model, format="cocotte-trace")))
    write("model", "not-an-object.json", "[1, 2, 3]\n")
    write("model", "empty.json", "")
    # JSON leaves a repeated key undefined: the reader refuses it rather than keep the last.
    write("model", "version-key-twice.json",
          step_text.replace(' "version": 3\n', ' "version": 3,\n "version": 1\n', 1))
    broken = json.loads(step_text)
    broken["groups"][0]["skills"][0]["points"] = [0, 1, 40]  # beyond training_points
    write("model", "point-out-of-range.json", json.dumps(broken))
    # The trees (version 3): preorder nodes as "inputs" and "values".
    broken = json.loads(step_text)
    tree = broken["groups"][0]["trees"][0]
    tree["inputs"], tree["values"] = tree["inputs"][:-1], tree["values"][:-1]
    write("model", "truncated-tree.json", json.dumps(broken))
    broken = json.loads(step_text)
    broken["groups"][0]["trees"][0] = {"inputs": [-1, -1], "values": [0, 1]}
    write("model", "nodes-after-the-last-leaf.json", json.dumps(broken))
    broken["groups"][0]["trees"][0] = {"inputs": [0, -1, -1], "values": [5.5, 0, 7]}
    write("model", "leaf-of-no-skill.json", json.dumps(broken))
    broken["groups"][0]["trees"][0] = {"inputs": [3, -1, -1], "values": [5.5, 0, 1]}
    write("model", "split-on-no-input.json", json.dumps(broken))
    broken["groups"][0]["trees"][0] = {"inputs": [0, -1, -1], "values": [5.5, 0]}
    write("model", "values-fewer-than-nodes.json", json.dumps(broken))
    broken = json.loads(step_text)
    broken["groups"][0]["trees"].append(broken["groups"][0]["trees"][0])
    write("model", "two-trees.json", json.dumps(broken))
    broken["groups"][0]["trees"] = []
    write("model", "no-tree.json", json.dumps(broken))
    # A well-formed form of degree 1 in two inputs (the learner rarely writes one).
    model = json.loads(arm_text)
    form = model["groups"][0]["skills"][0]["models"][0]
    form.update(degree=1, dims=["q0_0", "q0_1"], complexity=3, center=[0.5, 0.5],
                half_range=[0.5, 0.5], exponents=[[0, 0], [1, 0], [0, 1]],
                coefficients=[0.1, -0.2, 0.3], formula="")
    write("model", "degree-1-in-two-inputs.json", json.dumps(model, indent=1))
    form.update(degree=2, complexity=5)  # exponents and coefficients no longer match
    write("model", "wrong-exponents.json", json.dumps(model))
    learned_with_seeds("model", step_text)


def trace_seeds(cocotte):
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)

        def learn(name, data, structure, *options):
            out = scratch / name
            subprocess.run([cocotte, "learn", "--data", data, "--structure", structure,
                            "-o", scratch / "model.json", "--trace", out, *options],
                           check=True, stdout=subprocess.DEVNULL)
            text = out.read_text()
            write("trace", name, text)
            return text

        step = (STEP / "data.csv", STEP / "structure.txt")
        arm = (ARM / "training.csv", ARM / "structure.txt")
        step_text = learn("step-8-points.json", *step, "--points", "8", "--trees", "1")
        learn("step-12-points.json", *step, "--points", "12", "--trees", "1")
        learn("arm-10-points.json", *arm, "--points", "10", "--trees", "1")
        # Version 2's steps: COCOTTE+ pairs, batches and rollbacks, outliers.
        plus_text = learn("plus-step-10-points.json", *step, "--points", "10", "--trees", "1",
                          "--mode", "cocotte-plus")
        batch_text = learn("batches-step-12-points.json", *step, "--points", "12", "--trees", "1",
                           "--batches", "2")
        learn("plus-batches-step-10-points.json", *step, "--points", "10", "--trees", "1",
              "--mode", "cocotte-plus", "--batches", "2")
        # Version 4's steps: COCOTTE+'s passes, repeated until one changes nothing.
        passes_text = learn("plus-until-stable-step-12-points.json", *step, "--points", "12",
                            "--trees", "1", "--mode", "cocotte-plus", "--plus-passes",
                            "until-stable")
        learn("outliers-step-12-points.json", *step, "--points", "12", "--trees", "1",
              "--drop-outliers", "--outlier-max-points", "2")

    write("trace", "truncated.json", step_text[: len(step_text) // 2])
    trace = json.loads(step_text)
    write("trace", "version-3.json", json.dumps(dict(trace, version=3)))
    # A version 1 file cannot hold version 2's steps (nor version 4's passes, left out here).
    pairs_only = json.loads(plus_text)
    pairs_only["steps"] = [s for s in pairs_only["steps"] if s["kind"] != "pass"]
    write("trace", "pair-in-version-1.json", json.dumps(dict(pairs_only, version=1)))
    broken = json.loads(plus_text)
    pairs = [s for s in broken["steps"] if s["kind"] == "pair"]
    pairs[0]["outcome"] = "swap"
    write("trace", "unknown-pair-outcome.json", json.dumps(broken))
    broken = json.loads(plus_text)
    pairs = [s for s in broken["steps"] if s["kind"] == "pair"]
    pairs[0]["p"], pairs[0]["q"] = pairs[0]["q"], pairs[0]["p"]
    write("trace", "pair-p-after-q.json", json.dumps(broken))
    # A version 3 file cannot hold version 4's passes; each field of a pass step checked.
    write("trace", "pass-in-version-3.json", json.dumps(dict(json.loads(passes_text), version=3)))

    def broken_pass(name, index, **fields):
        broken = json.loads(passes_text)
        passes = [s for s in broken["steps"] if s["kind"] == "pass"]
        passes[index].update(fields)
        write("trace", name, json.dumps(broken))

    broken_pass("unknown-pass-step.json", 0, step="paused")
    broken_pass("unknown-pass-reason.json", -1, reason="tired")
    broken_pass("first-pass-counts-changes.json", 0, merges=2)
    broken_pass("pass-zero.json", 0, step="started", **{"pass": 0})
    broken_pass("stable-pass-that-changed.json", -1, steals=1)
    broken = json.loads(batch_text)
    rollbacks = [s for s in broken["steps"] if s["kind"] == "rollback"]
    if rollbacks:
        rollbacks[0]["step"] = "closed"
        write("trace", "unknown-rollback-step.json", json.dumps(broken))
    broken = json.loads(batch_text)
    batches = [s for s in broken["steps"] if s["kind"] == "batch"]
    batches[-1]["end_row"] = 0
    write("trace", "batch-ends-before-it-starts.json", json.dumps(broken))
    write("trace", "model-format.json", json.dumps(dict(trace, format="cocotte-model")))
    broken = json.loads(step_text)
    broken["steps"][0]["kind"] = "split"
    write("trace", "unknown-step-kind.json", json.dumps(broken))
    broken = json.loads(step_text)
    broken["steps"][0]["group"] = 3
    write("trace", "group-out-of-range.json", json.dumps(broken))
    broken = json.loads(step_text)
    broken["groups"][0]["outputs"] = ["nope"]
    write("trace", "unknown-output.json", json.dumps(broken))
    learned_with_seeds("trace", step_text)


def learned_with_seeds(target, text):
    """The optional learned_with record: absent (files from before it), with a scene, damaged."""
    document = json.loads(text)
    write(target, "without-learned-with.json",
          json.dumps({k: v for k, v in document.items() if k != "learned_with"}, indent=1))
    document["learned_with"]["scene"] = {"name": "step",
                                         "parameters": {"points": 40.0, "seed": 1.0, "noise": 0.04}}
    write(target, "learned-with-scene.json", json.dumps(document, indent=1))
    broken = json.loads(json.dumps(document))
    broken["learned_with"]["options"]["metric"] = "cosine"
    write(target, "learned-with-bad-metric.json", json.dumps(broken))
    broken = json.loads(json.dumps(document))
    broken["learned_with"]["options"]["forest_seed"] = -1
    write(target, "learned-with-negative-seed.json", json.dumps(broken))


def settings_seeds(writer):
    """Files the studio's writer made (defaults, a full session) and hostile edits of them."""
    with tempfile.TemporaryDirectory() as scratch:
        subprocess.run([writer, scratch], check=True)
        defaults = (pathlib.Path(scratch) / "defaults.json").read_text()
        session = (pathlib.Path(scratch) / "session.json").read_text()
    write("settings", "defaults.json", defaults)
    write("settings", "session.json", session)

    def edited(name, path, value):
        document = json.loads(session)
        *sections, key = path.split(".")
        node = document
        for section in sections:
            node = node[section]
        node[key] = value
        write("settings", name, json.dumps(document, indent=1))

    # Out of the clamped ranges (not damage), beyond the field's type (damage), wrong types.
    edited("huge-window.json", "window.width", 100000)
    edited("width-beyond-int.json", "window.width", 1e300)
    edited("width-beyond-int64.json", "window.height", 18446744073709551615)
    edited("negative-seed.json", "learner.forest_seed", -1)
    edited("negative-count.json", "learner.neighbours", -3)
    edited("tiny-scale.json", "layout.ui_scale", 1e-300)
    edited("scale-beyond-float.json", "layout.ui_scale", 1e300)
    edited("odd-replay-speed.json", "playback.replay_speed", 0.3)
    edited("width-is-text.json", "window.width", "wide")
    edited("window-is-a-list.json", "window", [1, 2])
    edited("batches-is-a-number.json", "learner.batches", 3)
    edited("unknown-mode.json", "learner.mode", "cocotte-pro")
    edited("unknown-passes.json", "learner.plus_passes", "twice")
    edited("unknown-metric.json", "learner.metric", "chebyshev")
    edited("unknown-explanation.json", "layout.explanation", "poem")
    edited("parameter-is-text.json", "session.parameters", {"points": "many"})
    edited("skill-names-not-a-list.json", "skill_names", {"a": 1})
    edited("bad-skill-names.json", "skill_names",
           [1, {"source": "s", "skill": -1, "digest": "d", "name": "n"},
            {"source": "s", "skill": 2, "digest": 3, "name": "n"},
            {"source": "s", "skill": 1.5, "digest": "d", "name": "n"},
            {"source": "s", "skill": 4, "digest": "d", "name": "kept"}])
    edited("other-format.json", "format", "cocotte-model")
    edited("format-is-a-number.json", "format", 1)
    # A file from before the learner section: session.seed was the forest's seed.
    old = json.loads(defaults)
    del old["learner"]
    old["session"]["seed"] = 7
    write("settings", "before-the-learner.json", json.dumps(old, indent=1))
    write("settings", "truncated.json", session[: len(session) // 2])
    write("settings", "number-overflow.json", session.replace('"speed": 2.5', '"speed": 1e400'))
    write("settings", "crlf.json", session.replace("\n", "\r\n"))
    write("settings", "duplicate-key.json",
          defaults.replace('"width": 1600', '"width": 1600, "width": 900', 1))
    write("settings", "not-an-object.json", "[1, 2, 3]\n")
    write("settings", "empty.json", "")
    write("settings", "nested.json", "[" * 500 + "]" * 500)


def script_seeds():
    """Every line kind of the README's --script section, and lines parse_script refuses."""
    write("script", "every-command.txt",
          "# every command once\n"
          "1 key Space\n2 key Left\n3 key Right\n4 key Home\n5 key End\n6 key R\n"
          "7 key [\n8 key ]\n9 key Tab\n10 key Escape\n"
          "11 move 100 200\n12 click 640 360\n13 screenshot frame-13.png\n14 state\n"
          "15 boxes\n16 drop data.csv structure.txt\n17 explore start\n18 explore pause\n"
          "19 explore resume\n20 explore cancel\n"
          "21 learner --mode cocotte-plus --batches 2\n22 learn\n23 wait\n24 quit\n")
    write("script", "out-of-order.txt", "5 state\n1 key End  # trailing comment\n5 boxes\n\n3 quit\n")
    write("script", "crlf-and-tabs.txt", "1\tkey\tSpace\r\n2 state\r\n")
    write("script", "learner-flags.txt",
          "1 learner --plus-passes until-stable --neighbours 3 --neighbour-margin 0.3\n"
          "2 learner --metric euclidean --trees 5 --forest-depth 4 --drop-outliers\n"
          "3 learner --batches-every 10 --forest-seed 9\n")
    write("script", "frame-zero.txt", "0 state\n")
    write("script", "frame-not-a-number.txt", "one state\n")
    write("script", "frame-beyond-int.txt", "99999999999 state\n")
    write("script", "no-command.txt", "3\n")
    write("script", "unknown-command.txt", "1 jump\n")
    write("script", "unknown-key.txt", "1 key Enter\n")
    write("script", "negative-pixel.txt", "1 move -1 5\n")
    write("script", "pixel-not-whole.txt", "1 click 1.5 2\n")
    write("script", "screenshot-two-files.txt", "1 screenshot a.png b.png\n")
    write("script", "drop-nothing.txt", "1 drop\n")
    write("script", "explore-unknown.txt", "1 explore faster\n")
    write("script", "learner-no-flags.txt", "1 learner\n")
    write("script", "learner-unknown-flag.txt", "1 learner --bogus 3\n")
    write("script", "learner-bad-value.txt", "1 learner --trees 0\n")
    write("script", "learner-points.txt", "1 learner --points 10\n")
    write("script", "learner-missing-value.txt", "1 learner --mode\n")
    write("script", "wait-with-word.txt", "1 wait now\n")
    write("script", "binary.txt", b"1 key \x00Space\n\xff\xfe 2 state\n")
    write("script", "empty.txt", "")


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: make_seeds.py PATH/TO/cocotte PATH/TO/settings_seeds")
    step_csv = (STEP / "data.csv").read_text()
    step_structure = (STEP / "structure.txt").read_text()
    arm_csv = head((ARM / "training.csv").read_text(), 6)
    arm_structure = (ARM / "structure.txt").read_text()
    csv_seeds(step_csv, arm_csv)
    structure_seeds(step_structure, arm_structure)
    dataset_seeds(step_structure, step_csv, arm_structure, arm_csv)
    model_seeds(sys.argv[1])
    trace_seeds(sys.argv[1])
    settings_seeds(sys.argv[2])
    script_seeds()


if __name__ == "__main__":
    main()
