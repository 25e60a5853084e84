# Refused: a union in the results (an explicit results struct).
@0xa405a4ef6d75ac77;

struct Choice {
  # One of two values.
  union {
    number @0 :Int32;
    # A number.
    name @1 :Text;
    # Or a name.
  }
}

interface Bad {
  # One unsupported method.
  take @0 () -> Choice;
  # Returns one of two.
}
