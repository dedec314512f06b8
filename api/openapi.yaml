openapi: 3.0.3
info:
  title: Curio API
  version: 0.1.0
  description: >
    Curio turns map images into terrain models learned by a curious simulated robot.
    This document covers what curio-server serves today: maps, exploration sessions, health,
    metrics, the planner catalogue, WebSocket streams and session results.
    Every error is application/problem+json with a title and a detail that says how to fix it.
servers:
  - url: http://127.0.0.1:8080
paths:
  /api/health:
    get:
      summary: Liveness and a count of stored maps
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
      summary: Delete a map and its files
      responses:
        "204": {description: Deleted}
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
        "200": {description: OK, content: {application/json: {schema: {type: object, properties: {parameters: {type: array, items: {type: object}}}}}}}
  /api/sessions:
    get:
      summary: All exploration sessions
      responses:
        "200": {description: OK, content: {application/json: {schema: {type: object, properties: {sessions: {type: array, items: {$ref: "#/components/schemas/Session"}}}}}}}
    post:
      summary: Create (and by default start) an exploration session on a ready map
      requestBody:
        required: true
        content: {application/json: {schema: {$ref: "#/components/schemas/SessionParams"}}}
      responses:
        "201": {description: Created, content: {application/json: {schema: {$ref: "#/components/schemas/Session"}}}}
        "409": {$ref: "#/components/responses/Problem"}
        "422": {$ref: "#/components/responses/Problem"}
        "503": {$ref: "#/components/responses/Problem"}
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
        content: {application/json: {schema: {type: object, required: [period_ms], properties: {period_ms: {type: integer, minimum: 1, maximum: 600000}}}}}
      responses:
        "200": {description: Changed, content: {application/json: {schema: {$ref: "#/components/schemas/Session"}}}}
        "404": {$ref: "#/components/responses/Problem"}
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
        (data.state, data.error), "results" (data = summary.json),
        "dropped" (count of frames this viewer missed), "goodbye" (reason) before the server closes.
        After each step (and after a hello) comes a binary frame with the online label grid:
        "CLG1", u32 session, u32 steps done, u16 cols, u16 rows, then cols*rows u16 labels,
        row-major, little-endian, 65535 for cells not yet visited. Browsers must be same-origin;
        with --token, add ?token=.
      responses:
        "101": {description: Switching protocols}
        "404": {$ref: "#/components/responses/Problem"}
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
        "200": {description: The file, as a download}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
  /api/maps/{id}/comparison:
    parameters: [{$ref: "#/components/parameters/MapId"}]
    get:
      summary: Every session on the map with its state and, when finished, its MI and NMI figures
      responses:
        "200": {description: OK, content: {application/json: {schema: {type: object}}}}
  /api/sessions/{id}/{action}:
    parameters:
      - {$ref: "#/components/parameters/SessionId"}
      - {name: action, in: path, required: true, schema: {type: string, enum: [pause, resume, step, stop]}}
    post:
      summary: Pause, resume, single-step (paused or created sessions) or stop a session (a stopped session that took steps gets the results of its path so far)
      responses:
        "202": {description: Accepted, content: {application/json: {schema: {$ref: "#/components/schemas/Session"}}}}
        "404": {$ref: "#/components/responses/Problem"}
        "409": {$ref: "#/components/responses/Problem"}
components:
  parameters:
    SessionId: {name: id, in: path, required: true, schema: {type: integer, minimum: 1}}
    MapId: {name: id, in: path, required: true, schema: {type: integer, minimum: 1}}
  responses:
    Problem:
      description: What was wrong and how to fix it
      content: {application/problem+json: {schema: {$ref: "#/components/schemas/Problem"}}}
  schemas:
    Problem:
      type: object
      required: [title, status, detail]
      properties:
        type: {type: string}
        title: {type: string}
        status: {type: integer}
        detail: {type: string}
    Health:
      type: object
      properties:
        status: {type: string, enum: [ok]}
        maps: {type: integer}
        sessions_restored: {type: boolean, description: "false while stored sessions are still being rebuilt after a start (a missing session may yet appear)"}
    Planners:
      type: object
      properties:
        planners:
          type: array
          items:
            type: object
            properties:
              name: {type: string}
              description: {type: string}
              params:
                type: array
                items:
                  type: object
                  properties:
                    name: {type: string}
                    default: {type: number}
                    min: {type: number}
                    max: {type: number}
                    description: {type: string}
    MapList:
      type: object
      properties: {maps: {type: array, items: {$ref: "#/components/schemas/Map"}}}
    SessionParams:
      type: object
      required: [map_id]
      properties:
        map_id: {type: integer}
        cell_px: {type: integer, minimum: 4, maximum: 256, default: 16, description: "cell size; the map's words are regrouped once per size"}
        planner: {type: string, enum: [random-walk, stochastic-coverage, word-perplexity, topic-perplexity, lawnmower, word-surprise], default: topic-perplexity}
        planner_params: {type: object, additionalProperties: {type: number}, description: "declared ranges: GET /api/planners"}
        K: {type: integer, minimum: 1, maximum: 1024, default: 16}
        alpha: {type: number, exclusiveMinimum: true, minimum: 0, default: 0.1}
        beta: {type: number, exclusiveMinimum: true, minimum: 0, default: 0.1}
        delta: {type: integer, minimum: 0, maximum: 64, default: 1}
        tau: {type: number, minimum: 0, maximum: 1, default: 0.5}
        mode: {type: string, enum: [budget, wall-clock], default: budget}
        budget: {type: integer, minimum: 1, maximum: 1000000000, default: 1000000}
        period_ms: {type: integer, minimum: 1, maximum: 600000, default: 200}
        steps: {type: integer, minimum: 1, maximum: 100000, default: 80}
        seed: {type: integer, minimum: 0, default: 1}
        start: {type: array, items: {type: integer}, minItems: 2, maxItems: 2, description: "[col, row]; drawn from the seed if absent"}
        autostart: {type: boolean, default: true}
    Cell:
      type: object
      properties:
        cell: {type: array, items: {type: integer}}
        words: {type: integer}
        visits: {type: integer}
        label: {type: integer, nullable: true}
        topic_counts: {type: array, items: {type: integer}, nullable: true}
        seen:
          type: object
          nullable: true
          description: the cell as it looked when last scored as a candidate (null if never)
          properties: {step: {type: integer}, planner: {type: number}, word_perplexity: {type: number}, topic_perplexity: {type: number}}
    Session:
      type: object
      properties:
        id: {type: integer}
        map_id: {type: integer}
        state: {type: string, enum: [created, running, paused, finished, failed, interrupted]}
        error: {type: string}
        steps_done: {type: integer}
        late_steps: {type: integer}
        has_truth: {type: boolean, description: "the map had labels at the first step: steps carry online_vs_truth"}
        results_ready: {type: boolean, description: "the results files exist (after a finished session's \"results\" frame)"}
        params: {type: object}
        last_step: {type: object, description: "position, the new cell's labels, candidates' weights and perplexities, topic weights, path perplexity"}
        links: {type: object}
    Map:
      type: object
      required: [id, name, width, height, status]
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
        error: {type: string}
        has_labels: {type: boolean}
        created_at: {type: string, format: date-time}
        words_summary: {type: object}
        links: {type: object}
