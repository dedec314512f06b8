#!/usr/bin/python3
"""Live responses of a real curio-server against api/openapi.yaml.

Starts the server on a free loopback port over a fresh data folder, drives
every documented operation (successes and errors), and checks each response:
its status is documented for that operation, its Curio-API-Version header is
the document's info.version, and a JSON body validates against the documented
schema with every object closed (a field the document does not describe fails,
as does a missing required one). The document itself may not hold a bare
`type: object` without properties. Uses Debian's python3-jsonschema and
python3-yaml (scripts/install-deps.sh --test).

usage: openapi_live_test.py CURIO_SERVER CURIO SOURCE_DIR
"""
import copy
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

import jsonschema
import yaml

server_bin, curio_bin, source = sys.argv[1:4]
document = yaml.safe_load(open(os.path.join(source, "api", "openapi.yaml")))
failures = []


def fail(message):
    failures.append(message)
    print("FAIL", message)


def bare_objects(node, where="#"):
    """Object schemas that say nothing of their fields."""
    found = []
    if isinstance(node, dict):
        if node.get("type") == "object" and "properties" not in node and "additionalProperties" not in node:
            found.append(where)
        for k, v in node.items():
            found += bare_objects(v, f"{where}/{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            found += bare_objects(v, f"{where}/{i}")
    return found


def as_json_schema(node):
    """OpenAPI 3.0 schemas as draft-4 JSON Schema: nullable becomes a null type,
    and every object with properties is closed to fields it does not name."""
    if isinstance(node, list):
        return [as_json_schema(v) for v in node]
    if not isinstance(node, dict):
        return node
    out = {}
    for k, v in node.items():
        # A properties map names fields (one may be called "format"): only its values are schemas.
        out[k] = {name: as_json_schema(sub) for name, sub in v.items()} if k == "properties" else as_json_schema(v)
    if out.pop("nullable", False):
        if "type" in out:
            out["type"] = [out["type"], "null"]
            if "enum" in out:
                out["enum"] = out["enum"] + [None]
    if "properties" in out and "additionalProperties" not in out:
        out["additionalProperties"] = False
    for k in ("example", "format"):
        out.pop(k, None)
    return out


for where in bare_objects(document):
    fail(f"api/openapi.yaml: a bare object at {where} (describe its properties)")
schemas = as_json_schema(document)
resolver = jsonschema.RefResolver(base_uri="", referrer=schemas)
version = document["info"]["version"]
exercised = set()


def operation(method, template):
    return document["paths"].get(template, {}).get(method.lower())


def documented_response(method, template, status):
    op = operation(method, template)
    if op is None:
        fail(f"{method} {template} is not in the document")
        return None
    response = op["responses"].get(str(status))
    if response is None:
        fail(f"{method} {template} answered {status}, a status the document does not list for it")
        return None
    while "$ref" in response:
        response = document["components"]["responses"][response["$ref"].split("/")[-1]]
    return response


def validate(method, template, status, content_type, body, headers):
    response = documented_response(method, template, status)
    if response is None:
        return
    exercised.add((method.lower(), template))
    if headers.get("Curio-API-Version") != version:
        fail(f"{method} {template} {status}: Curio-API-Version {headers.get('Curio-API-Version')!r}, not {version!r}")
    for name in response.get("headers", {}):
        if name not in headers:
            fail(f"{method} {template} {status}: no {name} header")
    content = response.get("content")
    if not content:
        return
    media = content_type.split(";")[0].strip()
    if media not in content:
        fail(f"{method} {template} {status}: content type {media} not documented ({', '.join(content)})")
        return
    schema = content[media].get("schema")
    if schema is None or not media.endswith("json"):
        return
    try:
        instance = json.loads(body)
    except ValueError:
        fail(f"{method} {template} {status}: a {media} body that is not JSON")
        return
    validator = jsonschema.Draft4Validator(as_json_schema(schema), resolver=resolver)
    for error in sorted(validator.iter_errors(instance), key=str)[:5]:
        path = "/".join(str(p) for p in error.absolute_path)
        fail(f"{method} {template} {status}: at /{path}: {error.message[:300]}")


def call(method, url, template, body=None, content_type="application/json", expect=None):
    data = body if isinstance(body, (bytes, type(None))) else json.dumps(body).encode()
    req = urllib.request.Request(base + url, data=data, method=method)
    if data is not None:
        req.add_header("Content-Type", content_type)
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            status, headers, raw = r.status, r.headers, r.read()
    except urllib.error.HTTPError as e:
        status, headers, raw = e.code, e.headers, e.read()
    validate(method, template, status, headers.get("Content-Type", ""), raw, headers)
    if expect is not None and status != expect:
        fail(f"{method} {url}: {status}, expected {expect}: {raw[:300]!r}")
    return status, headers, raw


def get_json(url, template):
    return json.loads(call("GET", url, template, expect=200)[2])


def upgrade(url, origin=None):
    """A WebSocket upgrade request by hand: its status line, headers and body."""
    host, port = base[len("http://"):].split(":")
    with socket.create_connection((host, int(port)), timeout=10) as s:
        lines = [f"GET {url} HTTP/1.1", f"Host: {host}:{port}", "Connection: Upgrade", "Upgrade: websocket",
                 "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==", "Sec-WebSocket-Version: 13"]
        if origin:
            lines.append(f"Origin: {origin}")
        s.sendall(("\r\n".join(lines) + "\r\n\r\n").encode())
        raw = b""
        while b"\r\n\r\n" not in raw:
            chunk = s.recv(4096)
            if not chunk:
                break
            raw += chunk
        head, _, rest = raw.partition(b"\r\n\r\n")
        status = int(head.split(b" ")[1])
        headers = dict(l.split(": ", 1) for l in head.decode().split("\r\n")[1:] if ": " in l)
        length = int(headers.get("Content-Length", "0"))
        while len(rest) < length:
            rest += s.recv(4096)
    validate("GET", "/api/sessions/{id}/stream", status, headers.get("Content-Type", ""), rest, headers)
    return status, rest


def wait_for(url, template, predicate, what):
    for _ in range(600):
        value = get_json(url, template)
        if predicate(value):
            return value
        time.sleep(0.05)
    fail(f"timed out waiting for {what}")
    return value


out = tempfile.mkdtemp(prefix="curio-openapi-")
server = None
try:
    subprocess.run([curio_bin, "world", "--cols", "8", "--rows", "8", "--world-topics", "3", "--seed", "3",
                    "--out", os.path.join(out, "w")], check=True, stdout=subprocess.DEVNULL)
    log = open(os.path.join(out, "server.log"), "w+")
    server = subprocess.Popen([server_bin, "--port", "0", "--data", os.path.join(out, "data"), "--static",
                               os.path.join(source, "web"), "--vocab", os.path.join(source, "data", "vocab")],
                              stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ, CURIO_CACHE_DIR=os.path.join(out, "cache")))
    base = None
    for _ in range(400):
        log.seek(0)
        m = re.search(r"http://127\.0\.0\.1:\d+", log.read())
        if m:
            base = m.group(0)
            break
        time.sleep(0.05)
    if not base:
        sys.exit("the server did not start")

    png = open(os.path.join(out, "w", "topics.png"), "rb").read()
    labels = open(os.path.join(out, "w", "labels.png"), "rb").read()
    get_json("/api/health", "/api/health")
    call("GET", "/api/metrics", "/api/metrics", expect=200)
    call("GET", "/api/openapi.yaml", "/api/openapi.yaml", expect=200)
    get_json("/api/planners", "/api/planners")
    get_json("/api/session-parameters", "/api/session-parameters")
    call("POST", "/api/maps", "/api/maps", png, "image/png", expect=400)  # no name
    call("POST", "/api/maps?name=w", "/api/maps", b"not an image", "image/png")
    m = json.loads(call("POST", "/api/maps?name=w", "/api/maps", png, "image/png", expect=202)[2])["id"]
    mp = f"/api/maps/{m}"
    call("PUT", mp + "/labels", "/api/maps/{id}/labels", labels, "image/png", expect=200)
    call("PUT", mp + "/labels", "/api/maps/{id}/labels", b"\x89PNG\r\n\x1a\nbroken", "image/png")
    wait_for(mp, "/api/maps/{id}", lambda r: r["status"] == "ready", "the map's words")
    get_json("/api/maps", "/api/maps")
    for picture in ("image", "thumbnail", "preview"):
        call("GET", f"{mp}/{picture}", "/api/maps/{id}/" + picture, expect=200)
    call("GET", "/api/maps/999", "/api/maps/{id}", expect=404)

    run = {"map_id": m, "steps": 6, "budget": 2000, "period_ms": 0, "K": 3, "autostart": False}
    call("POST", "/api/sessions", "/api/sessions", {**run, "steps": 0}, expect=422)
    call("POST", "/api/sessions", "/api/sessions", {**run, "map_id": 999}, expect=422)
    s = json.loads(call("POST", "/api/sessions", "/api/sessions", run, expect=201)[2])["id"]
    other = json.loads(call("POST", "/api/sessions", "/api/sessions", {**run, "planner": "random-walk"}, expect=201)[2])["id"]
    sp = f"/api/sessions/{s}"
    call("GET", sp + "/results.zip", "/api/sessions/{id}/results.zip", expect=409)
    call("GET", sp + "/results/summary.json", "/api/sessions/{id}/results/{file}", expect=409)
    call("POST", sp + "/resume", "/api/sessions/{id}/{action}", expect=409)
    call("POST", sp + "/fly", "/api/sessions/{id}/{action}", expect=404)
    call("PATCH", sp, "/api/sessions/{id}", {"period_ms": -1}, expect=422)
    call("PATCH", sp, "/api/sessions/{id}", {"period_ms": 0}, expect=200)
    call("POST", sp + "/start", "/api/sessions/{id}/{action}", expect=202)
    wait_for(sp, "/api/sessions/{id}", lambda r: r["results_ready"], "the session's results")
    get_json(sp, "/api/sessions/{id}")
    get_json(sp + "/cells/0/0", "/api/sessions/{id}/cells/{col}/{row}")
    call("GET", sp + "/cells/99/0", "/api/sessions/{id}/cells/{col}/{row}", expect=404)
    for f in ("summary.json", "path.csv", "labelling.png", "truth.png", "path.png", "model.curio"):
        call("GET", f"{sp}/results/{f}", "/api/sessions/{id}/results/{file}", expect=200)
    call("GET", sp + "/results/secret.txt", "/api/sessions/{id}/results/{file}", expect=404)
    call("GET", sp + "/results.zip", "/api/sessions/{id}/results.zip", expect=200)
    call("GET", "/api/sessions/999", "/api/sessions/{id}", expect=404)
    for q in ("", "?include=last_step", "?limit=1", f"?map_id={m}&state=finished&planner=topic-perplexity"):
        get_json("/api/sessions" + q, "/api/sessions")
    get_json("/api/sessions?experiment=1", "/api/sessions")
    call("GET", "/api/sessions?experiment=0", "/api/sessions", expect=400)
    get_json(mp + "/comparison", "/api/maps/{id}/comparison")
    call("GET", "/api/maps/999/comparison", "/api/maps/{id}/comparison", expect=404)
    status, body = upgrade(sp + "/stream", origin="http://elsewhere.example")
    if status != 403 or b"elsewhere.example" not in body:
        fail(f"a foreign origin's stream: {status} {body[:200]!r}, expected a 403 naming the origin")
    status, _ = upgrade(sp + "/stream")
    if status != 101:
        fail(f"a stream from no browser: {status}, expected 101")
    upgrade("/api/sessions/999/stream")

    # Experiments (the paper's experiment as a resource) on the same map.
    get_json("/api/experiment-parameters", "/api/experiment-parameters")
    spec = {"map_ids": [m], "planners": ["random-walk"], "lengths": [2, 4], "restarts": 1, "K": 3,
            "budget": 2000, "batch_sweeps": 5, "seed": 7}
    call("POST", "/api/experiments", "/api/experiments", {**spec, "lengths": []}, expect=422)
    x = json.loads(call("POST", "/api/experiments", "/api/experiments", spec, expect=201)[2])["id"]
    xp = f"/api/experiments/{x}"
    wait_for(xp, "/api/experiments/{id}", lambda e: e["state"] in ("finished", "failed"), "the experiment to finish")
    get_json("/api/experiments", "/api/experiments")
    call("POST", xp + "/cancel", "/api/experiments/{id}/{action}", expect=409)
    for table in ("runs", "aggregate"):
        get_json(f"{xp}/{table}", "/api/experiments/{id}/" + table)
        call("GET", f"{xp}/{table}?format=csv", "/api/experiments/{id}/" + table, expect=200)
    get_json(xp + "/jobs", "/api/experiments/{id}/jobs")
    call("GET", xp + "/results/runs.csv", "/api/experiments/{id}/results/{file}", expect=200)
    status, _ = upgrade(xp + "/stream")
    if status != 101:
        fail(f"an experiment's stream: {status}, expected 101")
    exercised.add(("get", "/api/experiments/{id}/stream"))
    call("DELETE", xp, "/api/experiments/{id}", expect=204)
    call("GET", xp, "/api/experiments/{id}", expect=404)

    call("DELETE", mp, "/api/maps/{id}", expect=409)
    call("DELETE", f"/api/sessions/{other}", "/api/sessions/{id}", expect=204)
    call("DELETE", f"/api/sessions/{other}", "/api/sessions/{id}", expect=404)
    call("DELETE", mp + "?with_sessions=yes", "/api/maps/{id}", expect=400)
    call("DELETE", mp + "?with_sessions=true", "/api/maps/{id}", expect=204)
    call("DELETE", mp, "/api/maps/{id}", expect=404)

    for template, ops in document["paths"].items():
        for method in ops:
            if method in ("get", "put", "post", "patch", "delete") and (method, template) not in exercised:
                fail(f"{method.upper()} {template} was never exercised by this test")
finally:
    if server:
        server.terminate()
        server.wait(timeout=30)
    shutil.rmtree(out, ignore_errors=True)

checked = len(exercised)
if failures:
    print(f"0 passed, {len(failures)} failed")
    sys.exit(1)
print(f"every live response matched api/openapi.yaml ({checked} operations exercised)")
