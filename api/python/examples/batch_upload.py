#!/usr/bin/python3
"""Uploads every map in a folder, with its labels where it has them, and
waits until all are ready.

A map's labels are the file beside it named NAME-labels.EXT (or
NAME_labels.EXT), e.g. dubai-t2.png and dubai-t2-labels.png. Maps already on
the server under the same name are skipped (--again uploads them anyway).
All uploads go first; word extraction runs on the server's workers while the
rest upload, and one progress bar follows them all. Prints a table of what is
on the server now.

    examples/batch_upload.py var/eval/maps
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Dict, List, Optional

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # curio_client from this tree, if not installed

from curio_client import Client, CurioError, Map, Problem, ProgressBar  # noqa: E402

IMAGES = (".png", ".jpg", ".jpeg", ".tif", ".tiff")
LABEL_SUFFIXES = ("-labels", "_labels")


def labels_of(image: Path) -> Optional[Path]:
    for suffix in LABEL_SUFFIXES:
        for ext in IMAGES:
            candidate = image.with_name(image.stem + suffix + ext)
            if candidate.is_file():
                return candidate
    return None


def maps_in(folder: Path) -> List[Path]:
    return sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGES and p.is_file()
                  and not any(p.stem.endswith(s) for s in LABEL_SUFFIXES))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path)
    parser.add_argument("--server", help="server URL (default $CURIO_SERVER or http://127.0.0.1:8080)")
    parser.add_argument("--token", help="access token (default $CURIO_TOKEN)")
    parser.add_argument("--again", action="store_true", help="upload maps the server already has by name")
    parser.add_argument("--timeout", type=float, default=3600, help="seconds to wait for every map's words")
    args = parser.parse_args()

    client = Client(args.server, args.token)
    images = maps_in(args.folder)
    if not images:
        print(f"batch_upload: no PNG, JPEG or TIFF maps in {args.folder}", file=sys.stderr)
        return 1
    known = {m.name for m in client.maps.list()}
    uploaded: Dict[str, Map] = {}
    failed: Dict[str, str] = {}
    for image in images:
        if image.name in known and not args.again:
            print(f"skip   {image.name} (on the server already)", file=sys.stderr)
            continue
        labels = labels_of(image)
        try:
            uploaded[image.name] = client.maps.upload(image, labels=labels, wait=False)
            print(f"upload {image.name}" + (f" with {labels.name}" if labels else " (no labels)"), file=sys.stderr)
        except Problem as e:
            failed[image.name] = f"{e.title}: {e.detail}"
            print(f"refused {image.name}: {e.detail}", file=sys.stderr)

    bar = ProgressBar("words")
    pending = dict(uploaded)
    deadline = time.monotonic() + args.timeout
    try:
        while pending and time.monotonic() < deadline:
            for name, record in list(pending.items()):
                uploaded[name] = client.maps.get(record)
                if uploaded[name].status != "extracting":
                    del pending[name]
            progress = [float(m.get("progress", 0)) for m in uploaded.values()]
            bar.update(sum(progress) / len(progress), f"{len(uploaded) - len(pending)}/{len(uploaded)} maps ready")
            if pending:
                time.sleep(0.5)
    finally:
        bar.close()
    for name in pending:
        failed[name] = f"not ready after {args.timeout:g} s"

    rows = [("id", "name", "size", "words", "labels", "status")]
    for m in sorted(client.maps.list(), key=lambda m: m.id):
        rows.append((str(m.id), m.name, f"{m['width']}x{m['height']}", str(m["words"]),
                     "yes" if m.has_labels else "no", m.status + (f" ({m['error']})" if m.get("error") else "")))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
    bad = [n for n, m in uploaded.items() if m.status == "failed"] + list(failed)
    return 1 if bad else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except CurioError as e:
        print(f"batch_upload: {e}", file=sys.stderr)
        sys.exit(1)
