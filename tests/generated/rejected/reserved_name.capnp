# Refused: a method name the generated classes use (XCounting::reset).
@0xb0beb37902242983;

interface Bad {
  # One unsupported method.
  reset @0 () -> ();
  # Collides with the counter's reset().
}
