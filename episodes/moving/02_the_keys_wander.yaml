# Issue 16: the keys move between the shoe rack, the hall table, the desk, the nightstand
# and the worktop of the small flat while the robot does not look; twice the user says where they put them.
episode: moving_keys_wander
label: "Memory: the keys move between the hall table, the desk, the nightstand and the worktop"
world: small_flat
seed: 2
commands:
  - say: Find the keys.
    user: {truthful: keys}
  - say: Find the keys.
    moves: [{keys: hall_table}]
    user: {truthful: keys}
  - say: Find the keys.
    moves: [{keys: desk}]
    user: {truthful: keys}
  - say: Find the keys.
    moves: [{keys: nightstand}]
    tell: I put the keys on the nightstand
    user: {truthful: keys}
  - say: Find the keys.
    moves: [{keys: hall_table}]
    user: {truthful: keys}
  - say: Find the keys.
    moves: [{keys: worktop}]
    tell: I left the keys on the counter
    user: {truthful: keys}
expect:
  - found: keys
