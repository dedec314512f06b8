# A Curio sweep as a Kubernetes Indexed Job: pod i runs shard i of N
# (JOB_COMPLETION_INDEX is set by Kubernetes). Needs an image with Curio built
# (see docker/) and a ReadWriteMany volume holding the maps and the results.
# After the Job completes, merge:
#   kubectl run curio-merge --rm -i --image=curio:latest --overrides='...same volume...' -- \
#     curio sweep-merge --inputs /data/sweep-1/runs-shard-*.csv --out /data/sweep-1
# In budget mode the merged table is identical to an unsharded run's.
apiVersion: batch/v1
kind: Job
metadata:
  name: curio-sweep
spec:
  completionMode: Indexed
  completions: 16          # N shards; keep SHARDS below equal to this
  parallelism: 16
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: curio:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              curio sweep --map /data/maps/mosaic.png --labels /data/maps/mosaic-labels.png
              --restarts 20 --budget 1000000 --seed 1 --threads 2
              --shard "${JOB_COMPLETION_INDEX}/${SHARDS}" --out /data/sweep-1
          env:
            - name: SHARDS
              value: "16"
            - name: CURIO_CACHE_DIR
              value: /data/sweep-1/cache
          resources:
            requests: {cpu: "2", memory: 4Gi}
            limits: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: curio-data
