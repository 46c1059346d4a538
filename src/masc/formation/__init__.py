"""Leader-follower formation control of fixed-wing UAVs with collision avoidance (seed Part I)."""
