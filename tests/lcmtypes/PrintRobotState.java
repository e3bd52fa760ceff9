// Decodes one wbc.robot_state_t payload (LCM encoding, fingerprint first)
// from the file named by the first argument with the Java classes of
// wbc_lcmtypes.jar, and prints its fields one per line:
//   <field> <index> <value>
// Doubles are printed with Double.toHexString, which is exact and which C's
// strtod parses. Used by lcm_java_decode_test.cc; exit status 1 on error.

import java.nio.file.Files;
import java.nio.file.Paths;

public class PrintRobotState {
  private static void put(String field, int index, String value) {
    System.out.println(field + " " + index + " " + value);
  }

  private static void put(String field, int index, double value) {
    put(field, index, Double.toHexString(value));
  }

  public static void main(String[] args) {
    if (args.length != 1) {
      System.err.println("usage: PrintRobotState <file with one robot_state_t payload>");
      System.exit(1);
    }
    try {
      byte[] data = Files.readAllBytes(Paths.get(args[0]));
      wbc.robot_state_t s = new wbc.robot_state_t(data);
      put("utime", 0, Long.toString(s.utime));
      put("seq", 0, Long.toString(s.seq));
      put("num_joints", 0, Integer.toString(s.num_joints));
      for (int i = 0; i < s.num_joints; ++i) {
        put("joint_name", i, s.joint_name[i]);
        put("q", i, s.q[i]);
        put("qd", i, s.qd[i]);
        put("tau", i, s.tau[i]);
      }
      for (int i = 0; i < 3; ++i) {
        put("base_position", i, s.base_position[i]);
        put("base_linear_velocity", i, s.base_linear_velocity[i]);
        put("base_angular_velocity", i, s.base_angular_velocity[i]);
      }
      for (int i = 0; i < 4; ++i) put("base_orientation", i, s.base_orientation[i]);
      put("num_wrenches", 0, Integer.toString(s.num_wrenches));
      for (int k = 0; k < s.num_wrenches; ++k) {
        put("wrench_frame", k, s.wrenches[k].frame);
        for (int i = 0; i < 3; ++i) {
          put("wrench_force", 3 * k + i, s.wrenches[k].force[i]);
          put("wrench_torque", 3 * k + i, s.wrenches[k].torque[i]);
        }
      }
    } catch (Exception e) {
      System.err.println("PrintRobotState: " + e);
      System.exit(1);
    }
  }
}
