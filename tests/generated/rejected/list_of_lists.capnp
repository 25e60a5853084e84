# Refused: a list of lists.
@0x8754217bbef151ab;

interface Bad {
  # One unsupported method.
  take @0 (rows :List(List(Int32))) -> ();
  # Takes a list of lists.
}
