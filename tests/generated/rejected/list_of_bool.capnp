# Refused: a List(Bool) result.
@0x9f4f2d42a3287ab7;

interface Bad {
  # One unsupported method.
  take @0 () -> (flags :List(Bool));
  # Returns a bit list.
}
