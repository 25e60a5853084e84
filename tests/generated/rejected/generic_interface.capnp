# Refused: a generic interface.
@0xf9275d6bed3eb831;

interface Bad(T) {
  # A generic interface.
  take @0 (thing :T) -> ();
  # Takes a T.
}
