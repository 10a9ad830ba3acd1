"""Independent oracles for robodyn's tests: code that shares nothing with robodyn."""
