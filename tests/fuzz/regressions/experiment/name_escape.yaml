name: ../../x
scenario: $SRC/scenarios/stand.yaml
trials: 1
