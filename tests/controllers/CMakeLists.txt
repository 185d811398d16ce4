# tests of controllers/
