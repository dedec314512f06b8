openapi: 3.0.3
info:
  title: Curio API
  version: 0.2.0
  description: >
    Curio turns map images into terrain models learned by a curious simulated robot.
    This document covers what curio-server serves today: maps, exploration sessions, health,
    metrics, the planner catalogue, WebSocket streams, session results, and experiments (the paper's
    experiment as a resource: its own section below).
    Every response carries the header Curio-API-Version (this document's version; also in
    /api/health). Every error is application/problem+json (Problem): a title, a detail that says
    how to fix it and, when one request field or query parameter is at fault, `field` naming it.
    Besides the errors listed per operation, any request may be refused from its header alone:
    400 (no Host, a target that is not UTF-8, an unknown query parameter), 401 (with --token, a
    change or stream without the token), 403 (a browser page of another origin), 421 (an unknown
    Host name), 413 (a body over the route's limit), 431 (headers over --max-header-kib), 503 (too
    many connections or uploads, with Retry-After). tests/api/ checks live responses against
    the schemas below, every field included.
servers:
  - url: http://127.0.0.1:8080
paths:
  /api/health:
    get:
      summary: Liveness, a count of stored maps, the server's and the API's versions
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/Health"}}}}
  /api/metrics:
    get:
      summary: Prometheus text metrics (maps by state, requests, errors, latency)
      responses:
        "200": {description: OK, content: {text/plain: {schema: {type: string}}}}
  /api/planners:
    get:
      summary: Every planner with its declared parameters and their ranges
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/Planners"}}}}
  /api/openapi.yaml:
    get:
      summary: This document
      responses:
        "200": {description: OK, content: {application/yaml: {schema: {type: string}}}}
  /api/maps:
    get:
      summary: All stored maps
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/MapList"}}}}
    post:
      summary: Upload a map image (raw PNG, JPEG or TIFF body); word extraction starts in the background
      parameters:
        - {name: name, in: query, required: true, schema: {type: string, minLength: 1, maxLength: 200}}
      requestBody:
        required: true
        content:
          image/png: {schema: {type: string, format: binary}}
          image/jpeg: {schema: {type: string, format: binary}}
          image/tiff: {schema: {type: string, format: binary}}
      responses:
        "202": {description: Stored; extracting words, content: {application/json: {schema: {$ref: "#/components/schemas/Map"}}}}
        "400": {$ref: "#/components/responses/Problem"}
        "413": {$ref: "#/components/responses/Problem"}
        "415": {$ref: "#/components/responses/Problem"}
        "422": {$ref: "#/components/responses/Problem"}
  /api/maps/{id}:
    parameters: [{$ref: "#/components/parameters/MapId"}]
    get:
      summary: One map's record, with extraction progress and a words summary
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/Map"}}}}
        "404": {$ref: "#/components/responses/Problem"}
    delete:
      summary: >
        Delete a map and its files. A map that sessions use is a 409 that says so, unless the
        request asks for its sessions to be deleted with it (?with_sessions=true: their files and
        records go first)
      parameters:
        - {name: with_sessions, in: query, required: false, schema: {type: string, enum: ["true", "false"], default: "false"}}
      responses:
        "204": {description: Deleted}
        "400": {$ref: "#/components/responses/Problem"}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
  /api/maps/{id}/labels:
    parameters: [{$ref: "#/components/parameters/MapId"}]
    put:
      summary: Upload the map's ground-truth label image (same size; each grey or RGB value a class)
      requestBody:
        required: true
        content:
          image/png: {schema: {type: string, format: binary}}
          image/tiff: {schema: {type: string, format: binary}}
      responses:
        "200": {description: Stored, content: {application/json: {schema: {$ref: "#/components/schemas/Map"}}}}
        "404": {$ref: "#/components/responses/Problem"}
        "413": {$ref: "#/components/responses/Problem"}
        "415": {$ref: "#/components/responses/Problem"}
        "422": {$ref: "#/components/responses/Problem"}
  /api/maps/{id}/image:
    parameters: [{$ref: "#/components/parameters/MapId"}]
    get:
      summary: The uploaded image, as uploaded
      responses:
        "200": {description: OK, content: {image/png: {}, image/jpeg: {}, image/tiff: {}}}
        "404": {$ref: "#/components/responses/Problem"}
  /api/maps/{id}/thumbnail:
    parameters: [{$ref: "#/components/parameters/MapId"}]
    get:
      summary: A PNG thumbnail (at most 256 px), once the words are extracted
      responses:
        "200": {description: OK, content: {image/png: {}}}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
  /api/maps/{id}/preview:
    parameters: [{$ref: "#/components/parameters/MapId"}]
    get:
      summary: A JPEG of the map at most 2048 px wide or high (what the web client draws under a run), once the words are extracted
      responses:
        "200": {description: OK, content: {image/jpeg: {}}}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
  /api/session-parameters:
    get:
      summary: Every session parameter with its default and range (or choices), as POST /api/sessions checks them
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/SessionParameters"}}}}
  /api/sessions:
    get:
      summary: >
        Exploration sessions in id order, a page at a time, filtered by map, state and planner;
        compact (no last_step) unless ?include=last_step. Follow `next` (or pass next_cursor as
        ?cursor=) for the next page. Unknown parameters are refused by name (400).
      parameters:
        - {name: map_id, in: query, required: false, schema: {type: integer, minimum: 1}}
        - {name: state, in: query, required: false, schema: {$ref: "#/components/schemas/SessionState"}}
        - {name: planner, in: query, required: false, schema: {$ref: "#/components/schemas/PlannerName"}}
        - {name: experiment, in: query, required: false, description: "only the sessions replaying this experiment's jobs", schema: {type: integer, minimum: 1}}
        - {name: limit, in: query, required: false, schema: {type: integer, minimum: 1, maximum: 1000, default: 100}}
        - {name: cursor, in: query, required: false, description: "next_cursor of the previous page (opaque)", schema: {type: string}}
        - {name: include, in: query, required: false, schema: {type: string, enum: [last_step]}}
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/SessionList"}}}}
        "400": {$ref: "#/components/responses/Problem"}
    post:
      summary: >
        Create (and by default start) an exploration session on a ready map. Sessions not yet
        ended (created, running, paused, interrupted) are limited by --max-sessions (503 with
        Retry-After when reached; finished ones do not count), all stored ones by
        --max-stored-sessions (507: delete some, after fetching their results.zip)
      requestBody:
        required: true
        content: {application/json: {schema: {$ref: "#/components/schemas/SessionParams"}}}
      responses:
        "201": {description: Created, content: {application/json: {schema: {$ref: "#/components/schemas/Session"}}}}
        "400": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
        "415": {$ref: "#/components/responses/Problem"}
        "422": {$ref: "#/components/responses/Problem"}
        "503": {$ref: "#/components/responses/Busy"}
        "507": {$ref: "#/components/responses/Problem"}
  /api/sessions/{id}:
    parameters: [{$ref: "#/components/parameters/SessionId"}]
    get:
      summary: One session's state, progress and last step
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/Session"}}}}
        "404": {$ref: "#/components/responses/Problem"}
    patch:
      summary: Change the step period of a session (the speed control), running or not; kept across restarts
      requestBody:
        required: true
        content: {application/json: {schema: {type: object, additionalProperties: false, required: [period_ms], properties: {period_ms: {type: integer, minimum: 0, maximum: 600000, description: "0: as fast as possible (budget mode only)"}}}}}
      responses:
        "200": {description: Changed, content: {application/json: {schema: {$ref: "#/components/schemas/Session"}}}}
        "400": {$ref: "#/components/responses/Problem"}
        "404": {$ref: "#/components/responses/Problem"}
        "415": {$ref: "#/components/responses/Problem"}
        "422": {$ref: "#/components/responses/Problem"}
    delete:
      summary: Stop and forget a session
      responses:
        "204": {description: Deleted}
        "404": {$ref: "#/components/responses/Problem"}
  /api/sessions/{id}/stream:
    parameters: [{$ref: "#/components/parameters/SessionId"}]
    get:
      summary: >
        WebSocket upgrade: the session's stream. Messages are JSON text frames
        {type, session, seq, sent_us, data}: "hello" (data = the session with its path, grid,
        history (per step: cell, path_word_perplexity, online_vs_truth), seen
        ([col, row, step, planner's perplexity, word perplexity, topic perplexity] of every cell
        scored as a candidate, as of the last time) and topic_colours; sent first and after a
        client's {"type":"resync"}), "step" (data = the step: cell, labels, candidates with weights
        and perplexities (the planner's, and word_perplexity (Eq. 7) and topic_perplexity (Eq. 8)
        whichever the planner), topic weights, path perplexity, online_vs_truth (MI/NMI of the visited
        cells' online labels against the truth, null without labels), topic_colours (K "#rrggbb",
        aligned to the truth's classes), late_steps (overran steps before this one)), "state"
        (data.state, data.error, data.actions), "results" (data = summary.json, or {error} when
        the results could not be computed), "dropped" (count of frames this viewer missed),
        "error" (detail: a client message that was not {"type":"resync"}), "goodbye" (reason)
        before the server closes. A session's stream ends after its results: "goodbye" with reason
        "the session has ended" and a normal close (1000); a viewer joining a session that has
        ended gets its hello, the results frame and that close. Other closes (deleted, the server
        stops) are 1001.
        After each step (and after a hello) comes a binary frame with the online label grid:
        "CLG1", u32 session, u32 steps done, u16 cols, u16 rows, then cols*rows u16 labels,
        row-major, little-endian, 65535 for cells not yet visited. Browsers must be same-origin
        (a page of another origin gets a 403 that says so); with --token, add ?token=.
      responses:
        "101": {description: Switching protocols}
        "401": {$ref: "#/components/responses/Problem"}
        "403": {$ref: "#/components/responses/Problem"}
        "404": {$ref: "#/components/responses/Problem"}
        "503": {$ref: "#/components/responses/Busy"}
  /api/sessions/{id}/cells/{col}/{row}:
    parameters:
      - {$ref: "#/components/parameters/SessionId"}
      - {name: col, in: path, required: true, schema: {type: integer, minimum: 0}}
      - {name: row, in: path, required: true, schema: {type: integer, minimum: 0}}
    get:
      summary: >
        One cell as the session sees it now: its word count, visits, topic counts of its words
        (null until visited; as of the latest step), and its perplexities when it was last scored as a
        candidate (null if never a candidate)
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/Cell"}}}}
        "404": {$ref: "#/components/responses/Problem"}
  /api/sessions/{id}/results/{file}:
    parameters:
      - {$ref: "#/components/parameters/SessionId"}
      - {name: file, in: path, required: true, schema: {type: string, enum: [summary.json, path.csv, labelling.png, path.png, truth.png, model.curio]}}
    get:
      summary: >
        A finished session's results: summary.json (path, MI and NMI against the map's labels and the
        batch labelling, per word and per cell, a random-label baseline; over_steps: the same figures
        for the model as it was at eight checkpoints along the path; topic_colours), path.csv,
        labelling.png (Z_p with a legend), truth.png (the ground truth in the same style and colours,
        when the map has labels), path.png (the path over the map), model.curio (docs/model-format.md)
      responses:
        "200":
          description: The file, as a download
          content:
            application/json: {schema: {$ref: "#/components/schemas/Summary"}}
            text/csv: {schema: {type: string}}
            image/png: {schema: {type: string, format: binary}}
            application/octet-stream: {schema: {type: string, format: binary}}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
  /api/sessions/{id}/results.zip:
    parameters: [{$ref: "#/components/parameters/SessionId"}]
    get:
      summary: >
        Every result file of a finished session in one ZIP archive, under session-{id}/ (the same
        bytes as /results/{file}; truth.png only when the map has labels)
      responses:
        "200": {description: The archive, as a download, content: {application/zip: {schema: {type: string, format: binary}}}}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
  /api/maps/{id}/comparison:
    parameters: [{$ref: "#/components/parameters/MapId"}]
    get:
      summary: Every session on the map (compact) with its state and, when finished, its MI and NMI figures
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/Comparison"}}}}
        "404": {$ref: "#/components/responses/Problem"}
  /api/sessions/{id}/{action}:
    parameters:
      - {$ref: "#/components/parameters/SessionId"}
      - {name: action, in: path, required: true, schema: {$ref: "#/components/schemas/SessionAction"}}
    post:
      summary: >
        Start a created session, pause a running one, resume a paused or interrupted one,
        single-step (created, paused or interrupted) or stop one (a stopped session that took
        steps gets the results of its path so far). Each session's `actions` lists those it
        allows now; any other is a 409 naming them
      responses:
        "202": {description: Accepted, content: {application/json: {schema: {$ref: "#/components/schemas/Session"}}}}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
  # ---------------------------------------------------------------------------
  # Experiments (issue 14, parts 1-2): the paper's experiment as a resource.
  # One job per map x planner x restart, each evaluated at every length, in
  # budget mode, on the server's workers with `curio sweep`'s engine.
  # ---------------------------------------------------------------------------
  /api/experiment-parameters:
    get:
      summary: What POST /api/experiments takes - its list fields, its scalar parameters (defaults, ranges, choices) and each planner's own parameters
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/ExperimentParameters"}}}}
  /api/experiments:
    get:
      summary: Every experiment the server holds, oldest first
      responses:
        "200":
          description: OK
          content: {application/json: {schema: {type: object, required: [experiments], properties: {experiments: {type: array, items: {$ref: "#/components/schemas/Experiment"}}}}}}
    post:
      summary: Start an experiment (queued while the running limit is reached)
      description: >
        Unknown fields are refused with the closest known name; every refusal names its field
        ("lengths[2]", "planners[1].planner_params.gamma", "restarts" for a request over the job limit).
        The runs table it ends with is byte for byte the runs.csv `curio sweep` writes for the same spec
        (maps named by their names' stems).
      requestBody:
        required: true
        content: {application/json: {schema: {$ref: "#/components/schemas/ExperimentRequest"}}}
      responses:
        "201":
          description: Created (Location names it)
          headers: {Location: {schema: {type: string}}}
          content: {application/json: {schema: {$ref: "#/components/schemas/Experiment"}}}
        "409": {description: "A map's words are not extracted yet, or the server holds --max-experiments experiments (delete one)", content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}}
        "422": {description: "The request is invalid: `field` names what", content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}}
        "503": {description: "--max-active-experiments are queued or running: retry after Retry-After seconds", headers: {Retry-After: {schema: {type: integer}}}, content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}}
  /api/experiments/{id}:
    parameters: [{$ref: "#/components/parameters/ExperimentId"}]
    get:
      summary: One experiment - state, progress, ETA, the actions allowed now, links
      responses:
        "200": {description: OK, content: {application/json: {schema: {$ref: "#/components/schemas/Experiment"}}}}
        "404": {$ref: "#/components/responses/Problem"}
    delete:
      summary: Delete an experiment at once (its jobs in flight are cancelled; its files go when they end)
      responses:
        "204": {description: Deleted}
        "404": {$ref: "#/components/responses/Problem"}
  /api/experiments/{id}/{action}:
    parameters:
      - {$ref: "#/components/parameters/ExperimentId"}
      - {name: action, in: path, required: true, schema: {type: string, enum: [cancel, resume]}}
    post:
      summary: Cancel a queued or running experiment, or resume a cancelled or failed one (finished jobs are kept; the rest rerun)
      responses:
        "202": {description: Accepted, content: {application/json: {schema: {$ref: "#/components/schemas/Experiment"}}}}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {description: "Not allowed in its state (the detail names what is)", content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}}
  /api/experiments/{id}/runs:
    parameters:
      - {$ref: "#/components/parameters/ExperimentId"}
      - {name: format, in: query, schema: {type: string, enum: [json, csv], default: json}}
    get:
      summary: The runs table of the jobs finished so far (every job once finished), one row per job and length, in canonical (job, length) order
      responses:
        "200":
          description: OK
          content:
            application/json: {schema: {$ref: "#/components/schemas/ExperimentRuns"}}
            text/csv: {schema: {type: string, description: "exactly `curio sweep`'s runs.csv once the experiment has finished"}}
        "400": {$ref: "#/components/responses/Problem"}
        "404": {$ref: "#/components/responses/Problem"}
  /api/experiments/{id}/aggregate:
    parameters:
      - {$ref: "#/components/parameters/ExperimentId"}
      - {name: format, in: query, schema: {type: string, enum: [json, csv], default: json}}
    get:
      summary: Mean, standard deviation (n - 1) and count over restarts per map x planner x length, for MI and NMI against the truth and against Z_b
      responses:
        "200":
          description: OK
          content:
            application/json: {schema: {$ref: "#/components/schemas/ExperimentAggregate"}}
            text/csv: {schema: {type: string, description: "map,planner,length, then <metric>_mean,<metric>_sd,<metric>_n per metric"}}
        "400": {$ref: "#/components/responses/Problem"}
        "404": {$ref: "#/components/responses/Problem"}
  /api/experiments/{id}/jobs:
    parameters: [{$ref: "#/components/parameters/ExperimentId"}]
    get:
      summary: Every job (map x planner x restart) and, once done, its run's seed and start cell
      responses:
        "200":
          description: OK
          content: {application/json: {schema: {type: object, required: [jobs], properties: {jobs: {type: array, items: {$ref: "#/components/schemas/ExperimentJob"}}}}}}
        "404": {$ref: "#/components/responses/Problem"}
  /api/experiments/{id}/results/{file}:
    parameters:
      - {$ref: "#/components/parameters/ExperimentId"}
      - {name: file, in: path, required: true, schema: {type: string, enum: [runs.csv, runs.json, aggregate.csv, mi_vs_truth.png, mi_vs_truth.svg, mi_vs_batch.png, mi_vs_batch.svg]}}
    get:
      summary: A finished experiment's result file - the runs table, what ran with the paired tests (as `curio sweep`'s runs.json), the aggregate table, the Fig. 4 plots
      responses:
        "200":
          description: The file, as an attachment
          content:
            text/csv: {schema: {type: string}}
            application/json:
              schema:
                type: object
                description: "curio sweep's runs.json: what ran, and the paired statistics"
                properties:
                  experiment: {type: integer}
                  map_ids: {type: array, items: {type: integer}}
                  maps: {type: array, items: {type: string}}
                  labels: {type: array, items: {type: string}}
                  ignore: {type: integer, nullable: true}
                  planners: {type: array, items: {type: string}}
                  lengths: {type: array, items: {type: integer}}
                  restarts: {type: integer}
                  seed: {type: integer}
                  shard: {type: string}
                  jobs: {type: integer}
                  threads: {type: integer}
                  kernel: {type: string}
                  seconds: {type: number}
                  parameters: {type: object, additionalProperties: true, description: "every run parameter, as in summary.json"}
                  planner_params: {type: object, additionalProperties: true, description: "each planner's parameters, by name"}
                  statistics: {type: object, additionalProperties: true, description: "the paired Wilcoxon tests, as curio sweep writes them"}
            image/png: {schema: {type: string, format: binary}}
            image/svg+xml: {schema: {type: string}}
        "404": {description: "No such experiment or file (a plot needs values to draw: mi_vs_truth needs labelled maps)", content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}}
        "409": {description: "Not finished yet: GET .../runs has the rows so far", content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}}
  /api/experiments/{id}/stream:
    parameters: [{$ref: "#/components/parameters/ExperimentId"}]
    get:
      summary: WebSocket stream of an experiment's progress
      description: >
        The session streams' envelope ({"type", "session", "seq", "sent_us", "data"}; "session" carries the
        experiment's id): a "hello" whose data is an ExperimentFrame, then a "progress" frame per finished
        job, a "state" frame per state change and a "results" frame when it has finished, each an
        ExperimentFrame; a "goodbye" when it is deleted or the server stops. {"type":"resync"} asks for a fresh hello.
      responses:
        "101": {description: Switching protocols}
        "404": {$ref: "#/components/responses/Problem"}
        "503": {$ref: "#/components/responses/Problem"}
components:
  parameters:
    SessionId: {name: id, in: path, required: true, schema: {type: integer, minimum: 1}}
    MapId: {name: id, in: path, required: true, schema: {type: integer, minimum: 1}}
    ExperimentId: {name: id, in: path, required: true, schema: {type: integer, minimum: 1}}
  headers:
    RetryAfter: {description: seconds to wait before retrying, schema: {type: integer, minimum: 1}}
  responses:
    Problem:
      description: What was wrong and how to fix it
      content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}
    Busy:
      description: A limit is reached for now; retry after Retry-After seconds
      headers: {Retry-After: {$ref: "#/components/headers/RetryAfter"}}
      content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}
  schemas:
    Problem:
      type: object
      required: [type, title, status, detail]
      properties:
        type: {type: string, description: "about:blank"}
        title: {type: string}
        status: {type: integer, minimum: 400, maximum: 599}
        detail: {type: string, description: what was wrong and how to fix it}
        field: {type: string, description: "the request field or query parameter at fault (\"steps\", \"planner_params.gamma\", \"limit\")"}
    Health:
      type: object
      required: [status, maps, sessions_restored, version, api_version, kernel]
      properties:
        status: {type: string, enum: [ok]}
        maps: {type: integer, minimum: 0}
        sessions_restored: {type: boolean, description: "false while stored sessions are still being rebuilt after a start (a missing session may yet appear)"}
        version: {type: string, description: curio-server's own version}
        api_version: {type: string, description: "this document's info.version, also sent as the Curio-API-Version header"}
        kernel: {type: string, description: "the Gibbs kernel chosen at run time (avx512, portable, ...)"}
    ParameterSpec:
      type: object
      description: One declared parameter, as the server checks it
      required: [name, type, description, default]
      properties:
        name: {type: string}
        type: {type: string, enum: [integer, number, string, boolean, cell, object]}
        description: {type: string}
        default: {nullable: true, description: "the default value (of the parameter's type), null when there is none"}
        min: {type: number, nullable: true}
        max: {type: number, nullable: true}
        exclusive_min: {type: boolean, description: "the minimum itself is not allowed"}
        enum: {type: array, items: {type: string}, description: the choices of a string parameter}
        unit: {type: string}
        required: {type: boolean}
        by_planner:
          type: object
          description: "planner_params only: each planner's own parameters"
          additionalProperties: {type: array, items: {$ref: "#/components/schemas/ParameterSpec"}}
    SessionParameters:
      type: object
      required: [parameters]
      properties:
        parameters: {type: array, items: {$ref: "#/components/schemas/ParameterSpec"}}
    Planners:
      type: object
      required: [planners]
      properties:
        planners:
          type: array
          items:
            type: object
            required: [name, description, params]
            properties:
              name: {$ref: "#/components/schemas/PlannerName"}
              description: {type: string}
              params: {type: array, items: {$ref: "#/components/schemas/ParameterSpec"}}
    PlannerName: {type: string, enum: [random-walk, stochastic-coverage, word-perplexity, topic-perplexity, lawnmower, word-surprise]}
    SessionState: {type: string, enum: [created, running, paused, finished, failed, interrupted]}
    SessionAction: {type: string, enum: [start, pause, resume, step, stop]}
    Coord: {type: array, items: {type: integer, minimum: 0}, minItems: 2, maxItems: 2, description: "[col, row]"}
    Time: {type: string, format: date-time, nullable: true, description: "UTC, ISO 8601; null: not yet"}
    Agreement:
      type: object
      nullable: true
      description: mutual information (bits) and normalised MI of two labellings; null when one is missing
      required: [mi_bits, nmi]
      properties:
        mi_bits: {type: number}
        nmi: {type: number}
    WordsAndCells:
      type: object
      required: [words, cells]
      properties:
        words: {$ref: "#/components/schemas/Agreement"}
        cells: {$ref: "#/components/schemas/Agreement"}
    RunParams:
      type: object
      description: every run parameter, defaults filled (GET /api/session-parameters)
      properties: &run_params
        cell_px: {type: integer, minimum: 4, maximum: 256, default: 16, description: "cell size; the map's words are regrouped once per size"}
        planner: {$ref: "#/components/schemas/PlannerName"}
        planner_params: {type: object, additionalProperties: {type: number}, description: "declared ranges: GET /api/planners"}
        K: {type: integer, minimum: 1, maximum: 1024, default: 16}
        alpha: {type: number, exclusiveMinimum: true, minimum: 0, default: 0.1}
        beta: {type: number, exclusiveMinimum: true, minimum: 0, default: 0.1}
        delta: {type: integer, minimum: 0, maximum: 64, default: 1}
        neighbourhood: {type: string, enum: [cross, square], default: cross}
        initialisation: {type: string, enum: [uniform, sequential], default: uniform}
        tau: {type: number, minimum: 0, maximum: 1, default: 0.5}
        mode: {type: string, enum: [budget, wall-clock], default: budget}
        budget: {type: integer, minimum: 1, maximum: 1000000000, default: 1000000}
        period_ms: {type: integer, minimum: 0, maximum: 600000, default: 200, description: "time between steps; 0: as fast as possible, never counted late (budget mode only)"}
        steps: {type: integer, minimum: 1, maximum: 1000000, default: 80}
        seed: {type: integer, minimum: 0, default: 1}
        start: {$ref: "#/components/schemas/Coord"}
        labelling_sweeps: {type: integer, minimum: 0, maximum: 10000, default: 20}
        batch_sweeps: {type: integer, minimum: 1, maximum: 100000, default: 100}
    SessionParams:
      type: object
      required: [map_id]
      properties:
        <<: *run_params
        map_id: {type: integer, minimum: 1}
        autostart: {type: boolean, default: true, description: "false: the session waits in state created for a start"}
        experiment: {type: integer, minimum: 1, description: "the experiment whose job this session runs again (its jobs' replay sets it)"}
    Candidate:
      type: object
      required: [cell, weight, perplexity]
      properties:
        cell: {$ref: "#/components/schemas/Coord"}
        weight: {type: number}
        perplexity: {type: number, description: the planner's own score}
        word_perplexity: {type: number, description: Eq. 7}
        topic_perplexity: {type: number, description: Eq. 8}
    Step:
      type: object
      nullable: true
      description: one step (the "step" frames' data; a session's last_step)
      required: [step, cell, revisit, labels, candidates, next, topic_weights, path_word_perplexity, refinement_tokens, refine_ms, plan_ms, online_vs_truth, topic_colours, late_steps]
      properties:
        step: {type: integer, minimum: 0}
        cell: {$ref: "#/components/schemas/Coord"}
        revisit: {type: boolean}
        labels: {type: array, items: {type: integer}, description: the topics of the cell's words after refinement}
        candidates: {type: array, items: {$ref: "#/components/schemas/Candidate"}}
        next: {$ref: "#/components/schemas/Coord"}
        topic_weights: {type: array, items: {type: number}}
        path_word_perplexity: {type: number}
        refinement_tokens: {type: integer}
        refine_ms: {type: number}
        plan_ms: {type: number}
        online_vs_truth: {$ref: "#/components/schemas/Agreement"}
        topic_colours: {type: array, items: {type: string}, description: "K \"#rrggbb\", aligned to the truth's classes"}
        late_steps: {type: integer, description: late steps before this one}
    SessionLinks:
      type: object
      required: [self, map, stream, results, results_archive]
      properties:
        self: {type: string}
        map: {type: string}
        stream: {type: string, description: the WebSocket stream}
        results: {type: string, description: summary.json (409 until results_ready)}
        results_archive: {type: string, description: every result file as one ZIP}
    Session:
      type: object
      required: [id, map_id, experiment, state, actions, error, steps_done, cell_px, late_steps, params, has_truth, results_ready, created_at, started_at, finished_at, links]
      properties: &session_properties
        id: {type: integer}
        map_id: {type: integer}
        experiment: {type: integer, nullable: true, description: "the experiment whose job it replays, else null"}
        state: {$ref: "#/components/schemas/SessionState"}
        actions: {type: array, items: {$ref: "#/components/schemas/SessionAction"}, description: "the actions it allows now (a created session: start, step, stop)"}
        error: {type: string, description: why it failed ("" otherwise)}
        steps_done: {type: integer, minimum: 0}
        cell_px: {type: integer}
        late_steps: {type: integer, minimum: 0, description: steps that ended after their slot (never with period_ms 0)}
        params: {$ref: "#/components/schemas/RunParams"}
        has_truth: {type: boolean, description: "the map had labels at the first step: steps carry online_vs_truth"}
        results_ready: {type: boolean, description: "the results files exist (after a finished session's \"results\" frame)"}
        results_error: {type: string, description: why the results could not be computed (absent otherwise)}
        created_at: {$ref: "#/components/schemas/Time"}
        started_at: {$ref: "#/components/schemas/Time"}
        finished_at: {$ref: "#/components/schemas/Time"}
        links: {$ref: "#/components/schemas/SessionLinks"}
        last_step: {$ref: "#/components/schemas/Step"}
    SessionList:
      type: object
      required: [sessions, next_cursor, next]
      properties:
        sessions: {type: array, items: {$ref: "#/components/schemas/Session"}}
        next_cursor: {type: string, nullable: true, description: "pass as ?cursor= for the next page; null on the last"}
        next: {type: string, nullable: true, description: "the next page's URL, with this request's filters"}
    ComparisonRow:
      type: object
      required: [id, map_id, state, steps_done, params, results_ready]
      properties:
        <<: *session_properties
        vs_truth: {$ref: "#/components/schemas/SummaryVsTruth"}
        vs_batch: {$ref: "#/components/schemas/WordsAndCells"}
        batch_vs_truth: {$ref: "#/components/schemas/WordsAndCells"}
    Comparison:
      type: object
      required: [map_id, sessions]
      properties:
        map_id: {type: integer}
        sessions: {type: array, items: {$ref: "#/components/schemas/ComparisonRow"}}
    Snapshot:
      type: object
      description: the "hello" frames' data
      properties:
        <<: *session_properties
        path: {type: array, items: {$ref: "#/components/schemas/Coord"}}
        grid: {type: object, required: [cols, rows, cell_px], properties: {cols: {type: integer}, rows: {type: integer}, cell_px: {type: integer}}}
        history:
          type: array
          items:
            type: object
            required: [step, cell, path_word_perplexity, online_vs_truth]
            properties:
              step: {type: integer}
              cell: {$ref: "#/components/schemas/Coord"}
              path_word_perplexity: {type: number}
              online_vs_truth: {$ref: "#/components/schemas/Agreement"}
        seen: {type: array, items: {type: array, items: {type: number}, minItems: 6, maxItems: 6}, description: "[col, row, step, planner's perplexity, word perplexity, topic perplexity]"}
        topic_colours: {type: array, items: {type: string}}
    SummaryVsTruth:
      type: object
      required: [words, cells, random_labels_words]
      properties:
        words: {$ref: "#/components/schemas/Agreement"}
        cells: {$ref: "#/components/schemas/Agreement"}
        random_labels_words: {$ref: "#/components/schemas/Agreement"}
    Summary:
      type: object
      description: "summary.json: a run's results, the same from `curio explore` and a session (the \"results\" frame's data)"
      required: [source, curio, map, parameters, steps, distinct_cells, path, vs_truth, vs_batch, batch_vs_truth, over_steps, topics, timings_s, started_at, finished_at]
      properties:
        source: {type: object, description: "where it came from: a session's {session, map_id}, or the CLI's files", properties: {session: {type: integer}, map_id: {type: integer}, map: {type: string}, labels: {type: string}}}
        curio: {type: object, required: [version, kernel], properties: {version: {type: string}, kernel: {type: string}}}
        map:
          type: object
          required: [name, width, height, cell_px, cells, words, has_truth]
          properties:
            name: {type: string}
            width: {type: integer}
            height: {type: integer}
            cell_px: {type: integer}
            cells: {type: integer}
            words: {type: integer}
            has_truth: {type: boolean}
        parameters: {$ref: "#/components/schemas/RunParams"}
        steps: {type: integer}
        distinct_cells: {type: integer}
        path: {type: array, items: {$ref: "#/components/schemas/Coord"}}
        vs_truth: {$ref: "#/components/schemas/SummaryVsTruth"}
        vs_batch: {$ref: "#/components/schemas/WordsAndCells"}
        batch_vs_truth: {$ref: "#/components/schemas/WordsAndCells"}
        over_steps:
          type: array
          description: the same figures for the model as it was at eight checkpoints along the path
          items:
            type: object
            required: [steps]
            properties:
              steps: {type: integer}
              vs_truth: {$ref: "#/components/schemas/WordsAndCells"}
              vs_batch: {$ref: "#/components/schemas/WordsAndCells"}
        topics:
          type: array
          items:
            type: object
            required: [topic, colour, legend]
            properties: {topic: {type: integer}, colour: {type: string}, legend: {type: string, description: "\"topic 3 = class 7\""}}
        timings_s:
          type: object
          required: [words, exploration, refinement, planning, batch_reference, labelling]
          properties:
            words: {type: number}
            exploration: {type: number}
            refinement: {type: number}
            planning: {type: number}
            batch_reference: {type: number}
            labelling: {type: number}
        started_at: {type: string, format: date-time}
        finished_at: {type: string, format: date-time}
    Cell:
      type: object
      required: [cell, words, visits, label, topic_counts, seen]
      properties:
        cell: {$ref: "#/components/schemas/Coord"}
        words: {type: integer}
        visits: {type: integer}
        label: {type: integer, nullable: true}
        topic_counts: {type: array, items: {type: integer}, nullable: true}
        seen:
          type: object
          nullable: true
          description: the cell as it looked when last scored as a candidate (null if never)
          required: [step, planner, word_perplexity, topic_perplexity]
          properties: {step: {type: integer}, planner: {type: number}, word_perplexity: {type: number}, topic_perplexity: {type: number}}
    MapList:
      type: object
      required: [maps]
      properties: {maps: {type: array, items: {$ref: "#/components/schemas/Map"}}}
    Map:
      type: object
      required: [id, name, width, height, file_bytes, format, status, progress, words, has_labels, created_at, links]
      properties:
        id: {type: integer}
        name: {type: string}
        width: {type: integer}
        height: {type: integer}
        file_bytes: {type: integer}
        format: {type: string, enum: [PNG, JPEG, TIFF]}
        status: {type: string, enum: [extracting, ready, failed]}
        progress: {type: number, minimum: 0, maximum: 1}
        words: {type: integer}
        error: {type: string, description: why extraction failed (absent otherwise)}
        has_labels: {type: boolean}
        created_at: {type: string}
        words_summary:
          type: object
          description: "once ready: per extractor (orb, textons, ...) its words and seconds, and the grid"
          properties:
            cell_px: {type: integer}
            cells: {type: integer}
            vocabulary: {type: integer}
          additionalProperties: {type: object, required: [words, seconds], properties: {words: {type: integer}, seconds: {type: number}}}
        links:
          type: object
          required: [self, image, thumbnail, preview]
          properties: {self: {type: string}, image: {type: string}, thumbnail: {type: string}, preview: {type: string}}
    # -------------------------------------------------------------------------
    # Experiments (issue 14, parts 1-2)
    # -------------------------------------------------------------------------
    ExperimentRequest:
      type: object
      required: [map_ids, planners, lengths]
      additionalProperties: false
      description: >
        The sweep's choices plus every run parameter a sweep shares (GET /api/experiment-parameters lists
        them with defaults and ranges: K, alpha, beta, delta, neighbourhood, initialisation, budget, tau,
        cell_px, labelling_sweeps, batch_sweeps). Per-job parameters (planner, planner_params, steps, start)
        and wall-clock ones (mode, period_ms) are refused: experiments run in budget mode.
      properties:
        map_ids: {type: array, minItems: 1, maxItems: 16, uniqueItems: true, items: {type: integer, minimum: 1}}
        planners:
          type: array
          minItems: 1
          maxItems: 16
          items:
            oneOf:
              - {type: string, description: "a planner name, or a variant \"name:key=value[:key=value]\" as `curio sweep --planners`"}
              - type: object
                required: [planner]
                additionalProperties: false
                properties:
                  planner: {type: string}
                  planner_params: {type: object, additionalProperties: {type: number}}
        lengths: {type: array, minItems: 1, maxItems: 32, items: {type: integer, minimum: 1, maximum: 1000000}}
        restarts: {type: integer, minimum: 1, maximum: 100000, default: 20, description: "jobs = maps x planners x restarts, at most --max-experiment-jobs (422 on restarts beyond)"}
        seed: {type: integer, minimum: 0, maximum: 9007199254740991, default: 1, description: "the sweep's seed, as `curio sweep --seed`"}
        K: {type: integer}
        alpha: {type: number}
        beta: {type: number}
        delta: {type: integer}
        neighbourhood: {type: string, enum: [cross, square]}
        initialisation: {type: string, enum: [uniform, sequential]}
        budget: {type: integer}
        tau: {type: number}
        cell_px: {type: integer}
        labelling_sweeps: {type: integer}
        batch_sweeps: {type: integer}
    ExperimentParameters:
      type: object
      required: [lists, parameters, planner_params]
      properties:
        lists: {type: array, items: {$ref: "#/components/schemas/ExperimentParameterSpec"}, description: "map_ids, planners, lengths (type list)"}
        parameters: {type: array, items: {$ref: "#/components/schemas/ExperimentParameterSpec"}}
        planner_params: {type: object, additionalProperties: {type: array, items: {$ref: "#/components/schemas/ExperimentParameterSpec"}}, description: "each planner's own parameters, by planner name"}
    ExperimentParameterSpec:
      type: object
      required: [name, type, description]
      properties:
        name: {type: string}
        type: {type: string, enum: [integer, number, string, boolean, cell, object, list]}
        default: {description: "the default value, if it has one"}
        min: {type: number}
        max: {type: number}
        exclusive_min: {type: boolean}
        enum: {type: array, items: {type: string}}
        unit: {type: string}
        description: {type: string}
        required: {type: boolean}
    Experiment:
      type: object
      required: [id, state, actions, error, maps, map_ids, planners, lengths, restarts, seed, parameters, progress, eta_s, created_at, started_at, finished_at, results_ready, links]
      properties:
        id: {type: integer}
        state: {type: string, enum: [queued, running, finished, cancelled, failed]}
        actions: {type: array, items: {type: string, enum: [cancel, resume]}, description: "the actions allowed now"}
        error: {type: string, description: "why it failed, else empty"}
        maps:
          type: array
          items: {type: object, required: [id, name], properties: {id: {type: integer}, name: {type: string, description: "as the runs table names it: the map's name without its extension"}}}
        map_ids: {type: array, items: {type: integer}}
        planners: {type: array, items: {type: string}, description: "as the runs table names them (an object entry becomes name:key=value)"}
        lengths: {type: array, items: {type: integer}}
        restarts: {type: integer}
        seed: {type: integer}
        parameters: {type: object, additionalProperties: true, description: "every shared run parameter as checked, defaults filled"}
        progress:
          type: object
          required: [jobs_done, jobs_total, fraction]
          properties: {jobs_done: {type: integer}, jobs_total: {type: integer}, fraction: {type: number, minimum: 0, maximum: 1}}
        eta_s: {type: number, nullable: true, description: "seconds left at this run's pace so far; null unless running and a job of this run has finished"}
        created_at: {type: string, format: date-time}
        started_at: {type: string, format: date-time, nullable: true}
        finished_at: {type: string, format: date-time, nullable: true, description: "when it finished, failed or was cancelled"}
        results_ready: {type: boolean, description: "the result files are written (finished)"}
        links:
          type: object
          required: [self, stream, runs, runs_csv, aggregate, jobs, results]
          properties:
            self: {type: string}
            stream: {type: string}
            runs: {type: string}
            runs_csv: {type: string}
            aggregate: {type: string}
            jobs: {type: string}
            results: {type: object, additionalProperties: {type: string}, description: "file name -> URL, once results_ready"}
    ExperimentRuns:
      type: object
      required: [columns, rows]
      properties:
        columns: {type: array, items: {type: string}, description: "runs.csv's header"}
        rows:
          type: array
          items:
            type: object
            description: "one per job and length; an agreement without a reference (no labels) is null"
            properties:
              job: {type: integer}
              map: {type: string}
              planner: {type: string}
              length: {type: integer}
              restart: {type: integer}
              seed: {type: integer, description: "the job's seed, below 2^53"}
              start_col: {type: integer}
              start_row: {type: integer}
              distinct_cells: {type: integer}
              mi_truth_words: {type: number, nullable: true}
              nmi_truth_words: {type: number, nullable: true}
              mi_truth_cells: {type: number, nullable: true}
              nmi_truth_cells: {type: number, nullable: true}
              mi_batch_words: {type: number, nullable: true}
              nmi_batch_words: {type: number, nullable: true}
              mi_batch_cells: {type: number, nullable: true}
              nmi_batch_cells: {type: number, nullable: true}
              mi_random_words: {type: number, nullable: true}
              mi_zb_truth_words: {type: number, nullable: true}
              nmi_zb_truth_words: {type: number, nullable: true}
              mi_zb_truth_cells: {type: number, nullable: true}
              nmi_zb_truth_cells: {type: number, nullable: true}
    MeanSd:
      type: object
      required: [mean, sd, n]
      properties:
        mean: {type: number, nullable: true}
        sd: {type: number, nullable: true, description: "sample standard deviation; null for n < 2"}
        n: {type: integer}
    ExperimentAggregate:
      type: object
      required: [metrics, rows]
      properties:
        metrics: {type: array, items: {type: string}}
        rows:
          type: array
          items: {$ref: "#/components/schemas/AggregateRow"}
    AggregateRow:
      type: object
      required: [map, planner, length, metrics]
      properties:
        map: {type: string}
        planner: {type: string}
        length: {type: integer}
        metrics:
          type: object
          description: "mi/nmi against the truth and the batch labels, per word and per cell"
          properties:
            mi_truth_words: {$ref: "#/components/schemas/MeanSd"}
            nmi_truth_words: {$ref: "#/components/schemas/MeanSd"}
            mi_truth_cells: {$ref: "#/components/schemas/MeanSd"}
            nmi_truth_cells: {$ref: "#/components/schemas/MeanSd"}
            mi_batch_words: {$ref: "#/components/schemas/MeanSd"}
            nmi_batch_words: {$ref: "#/components/schemas/MeanSd"}
            mi_batch_cells: {$ref: "#/components/schemas/MeanSd"}
            nmi_batch_cells: {$ref: "#/components/schemas/MeanSd"}
    ExperimentJob:
      type: object
      required: [index, map_id, map, planner, restart, done]
      properties:
        index: {type: integer}
        map_id: {type: integer}
        map: {type: string}
        planner: {type: string}
        restart: {type: integer}
        done: {type: boolean}
        seed: {type: integer, minimum: 0, maximum: 9007199254740991, description: "once done; below 2^53, so a session takes it"}
        seed_text: {type: string, description: "the seed in decimal (kept for clients of earlier versions, whose seeds were 64-bit)"}
        start: {type: array, items: {type: integer}, minItems: 2, maxItems: 2, description: "[col, row], once done"}
        replay:
          type: object
          additionalProperties: true
          description: >
            Once done: a body for POST /api/sessions that runs this job again as a session (map_id, the
            experiment's run parameters, this job's planner, planner_params, seed, start and the longest length
            as steps, period_ms 0). Its final agreement with the truth (summary.json vs_truth) is the job's at
            that length; its Z_b is its own (seeded by the job's seed), so the vs_batch numbers differ.
    ExperimentFrame:
      type: object
      required: [experiment, aggregate]
      properties:
        experiment: {$ref: "#/components/schemas/Experiment"}
        aggregate: {type: array, items: {$ref: "#/components/schemas/AggregateRow"}}
        job: {type: integer, nullable: true, description: "the job that just finished (progress frames)"}
