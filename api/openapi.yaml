openapi: 3.0.3
info:
  title: Curio API
  version: 0.1.0
  description: >
    Curio turns map images into terrain models learned by a curious simulated robot.
    This document covers what curio-server serves today: maps, health, metrics and the
    planner catalogue. Exploration sessions and streaming follow (issue 5).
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
components:
  parameters:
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
      properties: {status: {type: string, enum: [ok]}, maps: {type: integer}}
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
