"""Shared by the scripts the GUI tests run inside paraview (gui_remesh.py,
gui_load_state.py, gui_properties.py): they never raise, they record what happened in
KCVT_OUTPUT/result.json for check_gui_result.py. RunGUITest.cmake puts this folder on
PYTHONPATH.

    with recorded() as (result, out_dir):
        ...  # fill result; an exception ends the block with status "error"
"""
import contextlib
import json
import os
import traceback


@contextlib.contextmanager
def recorded():
    out_dir = os.environ["KCVT_OUTPUT"]
    result = {"status": "started"}
    try:
        yield result, out_dir
        result["status"] = "ok"
    except Exception:  # noqa: BLE001 (everything goes to the checker)
        result["status"] = "error"
        result["traceback"] = traceback.format_exc()
    finally:
        with open(os.path.join(out_dir, "result.json"), "w") as f:
            json.dump(result, f, indent=1, sort_keys=True)
