---
timestamp:
  secs: 1
  nanos: 0
entry: !gameState
  state: initial
---
timestamp:
  secs: 3
  nanos: 0
entry: !metadata
  timestamp: 2024-07-16T10:00:00+02:00
---
timestamp:
  secs: 4
  nanos: 500000000
entry: !action
  source: user
  action:
    type: goal
    args:
      side: home
---
entry: !gameState
  state: ready
)";
