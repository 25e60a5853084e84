# Refused: a generic method.
@0xfcf67f86b989e167;

interface Bad {
  # One unsupported method.
  take @0 [T] (thing :T) -> ();
  # Takes a T.
}
