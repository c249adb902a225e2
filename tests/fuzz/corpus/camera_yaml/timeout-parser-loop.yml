%YAML:1.0
---th:20
i“ž-ma
