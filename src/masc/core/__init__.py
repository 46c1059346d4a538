"""Value types, geometry, random generators and error types shared by every layer."""
