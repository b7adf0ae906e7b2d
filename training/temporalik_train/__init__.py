"""Temporal IK training: reads data sets built by `temporalik dataset build`, trains the LSTM, exports ONNX."""
