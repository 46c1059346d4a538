"""Pure vehicle models: ``step(state, command, dt, params, rng) -> state`` on arrays of many vehicles."""
