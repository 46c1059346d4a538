"""Distributed target search by fixed-wing UAVs (seed Part IV): log-odds maps, exact or consensus fusion,
geodesic Voronoi cells, a lane auction with Dubins approaches. See ``docs/search.md``."""
