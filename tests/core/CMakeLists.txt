# owned by the core test suite
