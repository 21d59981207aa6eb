"""The promtool test of one alert of hotbed-rules.yml on one recorded series, as YAML: the alert
silent one scrape before `first` and firing at `first` with its labels and annotations (and,
if named, other alerts silent at `first`). Used by record_series.py and
record_forecast_series.py."""

SCRAPE_S = 15


def minutes(k):
    """The evaluation time of scrape k, as promtool writes durations."""
    return f"{k * SCRAPE_S // 60}m{k * SCRAPE_S % 60}s"


def rule_test_yaml(comment, series, values, alert, first, severity, labels, summary,
                   description, silent_alerts=()):
    """`comment`: the header lines (without '# '); `values`: the scraped values as promtool
    reads them; `labels`: dict of the series' labels; `description`: its lines."""
    label_text = ", ".join(f'{k}="{v}"' for k, v in labels.items())
    header = "\n".join("# " + line for line in comment)
    expected = "\n".join(f"              {k}: {v}" for k, v in labels.items())
    text = "\n".join("                " + line for line in description)
    silent = "".join(f"""
      - eval_time: {minutes(first)}
        alertname: {other}
        exp_alerts: []""" for other in silent_alerts)
    return f"""{header}
rule_files:
  - hotbed-rules.yml
evaluation_interval: {SCRAPE_S}s
tests:
  - interval: {SCRAPE_S}s
    input_series:
      - series: '{series}{{{label_text}}}'
        values: "{values}"
    alert_rule_test:
      - eval_time: {minutes(first - 1)}
        alertname: {alert}
        exp_alerts: []
      - eval_time: {minutes(first)}
        alertname: {alert}
        exp_alerts:
          - exp_labels:
              severity: {severity}
{expected}
            exp_annotations:
              summary: "{summary}"
              description: >-
{text}{silent}
"""
