// Loads every class of the cairn lcmtypes jar the way lcm-spy does (by its
// fingerprint), builds a default instance, encodes it and decodes it again.
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.lang.reflect.Constructor;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Enumeration;
import java.util.List;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;

public class CairnTypeCheck {
  public static void main(String[] args) throws Exception {
    List<String> names = new ArrayList<>();
    try (JarFile jar = new JarFile(args[0])) {
      for (Enumeration<JarEntry> e = jar.entries(); e.hasMoreElements();) {
        String entry = e.nextElement().getName();
        if (entry.endsWith(".class") && !entry.contains("$")) {
          names.add(entry.substring(0, entry.length() - 6).replace('/', '.'));
        }
      }
    }
    Collections.sort(names);
    int failures = 0;
    for (String name : names) {
      try {
        Class<?> cls = Class.forName(name);
        long fingerprint = cls.getField("LCM_FINGERPRINT").getLong(null);
        Object msg = cls.getConstructor().newInstance();
        for (java.lang.reflect.Field field : cls.getFields()) {
          if (field.getType() == String.class) field.set(msg, "");
        }
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        cls.getMethod("encode", java.io.DataOutput.class).invoke(msg, new DataOutputStream(bytes));
        Constructor<?> decode = cls.getConstructor(java.io.DataInput.class);
        decode.newInstance(new DataInputStream(new ByteArrayInputStream(bytes.toByteArray())));
        System.out.printf("ok %s %016x%n", name, fingerprint);
      } catch (Throwable t) {
        Throwable cause = t.getCause() != null ? t.getCause() : t;
        System.out.println("FAIL " + name + ": " + cause);
        failures++;
      }
    }
    System.out.println(names.size() + " types, " + failures + " failures");
    System.exit(failures == 0 && !names.isEmpty() ? 0 : 1);
  }
}
