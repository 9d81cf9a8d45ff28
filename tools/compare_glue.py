"""Compare the glued values of executed notebooks in two folders (before and after a refactor).

Every glue output (myst-nb's ``scrapbook`` metadata) is compared: text values exactly, figures
by their PNG bytes. Run the same notebooks with papermill on both code versions, then

    .venv/bin/python tools/compare_glue.py before/ after/
"""

import json
import sys
from pathlib import Path


def glued(path):
    """``{key: (text values as JSON, images as JSON)}`` of every glue output of a notebook."""
    nb = json.loads(Path(path).read_text())
    out = {}
    for cell in nb["cells"]:
        for o in cell.get("outputs", []):
            meta = o.get("metadata", {})
            key = (meta.get("scrapbook") or {}).get("name")
            if key is None:
                continue
            data = o.get("data", {})
            text = {
                k: "".join(v) if isinstance(v, list) else v
                for k, v in data.items()
                if "image" not in k
            }
            images = {k: v for k, v in data.items() if "image" in k}
            out[key] = (json.dumps(text, sort_keys=True), json.dumps(images, sort_keys=True))
    return out


def main() -> int:
    """Print, per notebook, how many glued values differ; exit 1 if any does."""
    differing = 0
    a_dir, b_dir = Path(sys.argv[1]), Path(sys.argv[2])
    total = figs = 0
    for a in sorted(a_dir.glob("*.ipynb")):
        ga, gb = glued(a), glued(b_dir / a.name)
        keys = set(ga) | set(gb)
        text_diff = [k for k in keys if (ga.get(k) or ("", ""))[0] != (gb.get(k) or ("", ""))[0]]
        img = [k for k in keys if k in ga and ga[k][1] != "{}"]
        img_diff = [k for k in img if ga[k][1] != (gb.get(k) or ("", ""))[1]]
        total += len(ga)
        figs += len(img)
        differing += len(text_diff) + len(img_diff)
        print(
            f"{a.name}: {len(ga)} keys before / {len(gb)} after; text values differing: {len(text_diff)}; "
            f"figures {len(img)}, PNG bytes differing: {len(img_diff)}"
        )
        for k in sorted(text_diff):
            print("   ", k, ga.get(k, ("",))[0][:150], "->", gb.get(k, ("",))[0][:150])
        if img_diff:
            print("    figures differing:", sorted(img_diff))
    print("total keys compared:", total, "of which figures:", figs)
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
