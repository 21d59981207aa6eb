# Prometheus alerting rules for hotbed-server (/metrics on its --http listener; the metrics are
# listed in server/metrics/server_metrics.h). Tested with `promtool test rules
# hotbed-rules.test.yml` on a series recorded from a bed that defluidized (make test).
groups:
  - name: hotbed
    rules:
      # The index (docs/model.md §21) stays near 0.1–0.3 while a bed bubbles freely and
      # reaches 0.5 about halfway through a defluidization (docs/paper.md §5): act then. A
      # defluidizing bed then hovers around 0.5 (0.47–0.51 in the study's runs), so the rule
      # fires when the index touched 0.5 within two minutes while its average was near it
      # (not a lone spike from a bubbling bed), and keeps firing while that lasts.
      - alert: HotbedBedDefluidizing
        expr: >-
          max_over_time(hotbed_job_defluidization_index[2m]) >= 0.5
          and avg_over_time(hotbed_job_defluidization_index[2m]) >= 0.45
        labels:
          severity: page
        annotations:
          summary: "Bed {{ $labels.name }} ({{ $labels.job_id }}) is defluidizing"
          description: >-
            Defluidization index up to {{ $value | printf "%.2f" }} in the last two minutes:
            agglomerates hold the bottom of the bed and bubbling is fading. Lower the inlet gas
            temperature or raise the velocity, or stop the run.
      - alert: HotbedBedLosingFluidization
        expr: avg_over_time(hotbed_job_defluidization_index[5m]) >= 0.35
        for: 5m
        labels:
          severity: warning
        annotations:
          summary: "Bed {{ $labels.name }} ({{ $labels.job_id }}) is losing fluidization"
          description: >-
            Defluidization index {{ $value | printf "%.2f" }} on average over 5 minutes, for 5
            minutes (a freely bubbling bed stays below 0.3).
      # The forecast (docs/model.md §22) is present only while the index's trend expects the
      # alarm within 12 s of bed time; its median error on the study's runs is about 40 %
      # (docs/paper.md §7), so this is a warning to look, not a page. It must hold for two
      # minutes: a lone frame's forecast from a noisy index is not one.
      - alert: HotbedDefluidizationExpected
        expr: hotbed_job_defluidization_forecast_seconds < 12
        for: 2m
        labels:
          severity: warning
        annotations:
          summary: "Bed {{ $labels.name }} ({{ $labels.job_id }}) is expected to defluidize"
          description: >-
            Defluidization alarm expected in {{ $value | printf "%.1f" }} s of bed time, by the
            trend of the defluidization index. Check the bed before it locks: lower the inlet
            gas temperature or raise the velocity.
      - alert: HotbedQueueBacklog
        expr: hotbed_queue_length > 100
        for: 30m
        labels:
          severity: warning
        annotations:
          summary: "{{ $value }} hotbed jobs have been waiting for 30 minutes"
          description: "Add workers (--max-concurrent) or run the jobs on Slurm (--executor slurm)."
