# hotbed-server on Kubernetes: one replica owning its SQLite store on a persistent volume
# (SQLite is the embedded store; several servers sharing one queue need the PostgreSQL store,
# which does not exist yet). Probes use the gRPC health protocol the server serves
# (Kubernetes 1.24+ `grpc` probes). Tokens come from a Secret:
#   kubectl create secret generic hotbed-tokens --from-file=tokens=./tokens
#   kubectl apply -f deploy/kubernetes/hotbed-server.yaml
apiVersion: v1
kind: Service
metadata:
  name: hotbed-server
  labels: {app: hotbed-server}
spec:
  selector: {app: hotbed-server}
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: hotbed-server
spec:
  serviceName: hotbed-server
  replicas: 1
  selector:
    matchLabels: {app: hotbed-server}
  template:
    metadata:
      labels: {app: hotbed-server}
    spec:
      # SIGTERM drains: running jobs checkpoint; allow time for the largest checkpoint.
      terminationGracePeriodSeconds: 300
      securityContext: {fsGroup: 999}
      containers:
        - name: hotbed-server
          image: hotbed-server:latest
          ports:
            - {name: grpc, containerPort: 50051}
          args: []
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {memory: 8Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
            - {name: tokens, mountPath: /etc/hotbed, readOnly: true}
          startupProbe:
            grpc: {port: 50051}
            failureThreshold: 30
            periodSeconds: 2
          readinessProbe:
            grpc: {port: 50051}
            periodSeconds: 10
          livenessProbe:
            grpc: {port: 50051}
            periodSeconds: 20
            failureThreshold: 3
      volumes:
        - name: tokens
          secret:
            secretName: hotbed-tokens
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests: {storage: 50Gi}
