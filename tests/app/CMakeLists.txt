# tests/app: owned by the app work
