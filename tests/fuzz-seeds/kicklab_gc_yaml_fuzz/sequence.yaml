- timestamp:
    secs: 0
    nanos: 0
  entry: !metadata
    creator: GameController
    version: 1
    timestamp: 2023-07-06T08:12:30.5Z
    params:
      game:
        teams:
          home:
            number: 5
- timestamp:
    secs: 2
    nanos: 250000000
  entry: !gameState
    sides: homeDefendsLeftGoal
    phase: firstHalf
    state: initial
    setPlay: noSetPlay
- timestamp:
    secs: 10
    nanos: 0
  entry: !action
    source: user
    action:
      type: waitForReady
      args: null
- timestamp:
    secs: 10
    nanos: 0
  entry: !gameState
    state: ready
    teams:
      home:
        score: 0
- timestamp:
    secs: 11
    nanos: 0
  entry: !statusMessage
    host: 10.0.5.13
    data: AAEC
- timestamp:
    secs: 12
    nanos: 0
  entry: !gameState
    state: ready
- timestamp:
    secs: 55
    nanos: 0
  entry: !gameState
    state: set
- timestamp:
    secs: 60
    nanos: 500000000
  entry: !action
    source: user
    action:
      type: freeSetPlay
      args: null
- timestamp:
    secs: 60
    nanos: 500000000
  entry: !gameState
    state: playing
- timestamp:
    secs: 61
    nanos: 0
  entry: !someFutureEntry
    whatever: 1
- timestamp:
    secs: 200
    nanos: 0
  entry: !action
    source: user
    action:
      type: goal
      args:
        side: away
- timestamp:
    secs: 201
    nanos: 0
  entry: !gameState
    state: standby
- timestamp: {secs: 300, nanos: 0}
  entry: end
- timestamp:
    secs: 301
  entry: !gameState
    state: [unclosed
